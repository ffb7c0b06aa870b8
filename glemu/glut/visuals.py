"""Visuals (the framebuffer configurations a window can get) and how glutInitDisplayMode
and glutInitDisplayString choose one: a fixed policy for the mode bits, GLUT 3.7's
criteria matcher (glut_dstr.c) for the display string."""
import re
from dataclasses import dataclass

from core import formats as _formats

from .enums import (GLUT_ACCUM, GLUT_ALPHA, GLUT_DEPTH, GLUT_DOUBLE, GLUT_INDEX,
                    GLUT_LUMINANCE, GLUT_STENCIL, GLUT_STEREO)
from .state import _state, _warning

COLOR_BITS = 8  # red, green and blue bits of every visual (RGBA8 colour buffers)
ACCUM_BITS = 16  # accumulation bits per channel, when there is an accumulation buffer


@dataclass(frozen=True)
class Visual:
    """One framebuffer configuration, described by GLX visual attributes."""
    id: int
    double: int
    alpha: int
    ds_format: _formats.DepthStencilFormat
    accum: int
    accum_alpha: int

    def cap(self, name):
        """The GLX attribute `name` of this visual (names as in glut_dstr.c's capstr)."""
        return {
            "rgba": 1, "bufsize": 3 * COLOR_BITS + self.alpha, "double": self.double,
            "stereo": 0, "auxbufs": 0, "red": COLOR_BITS, "green": COLOR_BITS,
            "blue": COLOR_BITS, "alpha": self.alpha, "depth": self.ds_format.depth_bits,
            "stencil": self.ds_format.stencil_bits, "acred": self.accum,
            "acgreen": self.accum, "acblue": self.accum, "acalpha": self.accum_alpha,
            "level": 0, "xvisual": self.id, "transparent": 0, "samples": 0,
            "xstaticgray": 0, "xgrayscale": 0, "xstaticcolor": 0, "xpseudocolor": 0,
            "xtruecolor": 1, "xdirectcolor": 0, "slow": 0, "conformant": 1,
        }[name]


def _build_visuals():
    visuals = []
    for double in (0, 1):
        for alpha in (0, COLOR_BITS):
            for ds in _formats.FORMATS.values():
                for accum, accum_alpha in ((0, 0), (ACCUM_BITS, 0), (ACCUM_BITS, ACCUM_BITS)):
                    visuals.append(Visual(0x21 + len(visuals), double, alpha, ds, accum, accum_alpha))
    return tuple(visuals)


VISUALS = _build_visuals()


def _visual_like(double, alpha, ds_format, accum, accum_alpha):
    for v in VISUALS:
        if (v.double, v.alpha, v.ds_format, v.accum, v.accum_alpha) == (
                double, alpha, ds_format, accum, accum_alpha):
            return v
    raise AssertionError("visual list lacks a configuration the mode policy uses")


def visual_for_mode(mode):
    """The visual glutInitDisplayMode(mode) gets, or None. Returns (visual, treat_as_single)."""
    if mode & (GLUT_LUMINANCE | GLUT_INDEX | GLUT_STEREO):
        # No luminance (unimplemented in GLUT 3.7 too), colour index or stereo visuals.
        return None, False
    # GLUT_MULTISAMPLE without multisample visuals: GLUT retries without it.
    depth, stencil = bool(mode & GLUT_DEPTH), bool(mode & GLUT_STENCIL)
    ds = {(False, False): _formats.NONE, (True, False): _formats.D24X8,
          (False, True): _formats.S8, (True, True): _formats.D24S8}[depth, stencil]
    alpha = COLOR_BITS if mode & GLUT_ALPHA else 0
    accum = ACCUM_BITS if mode & GLUT_ACCUM else 0
    # GLUT asks for accumulation alpha only together with GLUT_ALPHA.
    accum_alpha = accum if mode & GLUT_ALPHA else 0
    return _visual_like(1 if mode & GLUT_DOUBLE else 0, alpha, ds, accum, accum_alpha), False


# --- glutInitDisplayString: GLUT 3.7's criteria (glut_dstr.c) ---------------------------

EQ, NEQ, LTE, GTE, GT, LT, MIN = "=", "!=", "<=", ">=", ">", "<", "~"

# Window criteria GLUT always puts first: normal plane, not transparent.
_REQUIRED_WINDOW_CRITERIA = (("level", EQ, 0), ("transparent", EQ, 0))
_REQUIRED_WINDOW_MASK = {"level", "transparent"}

_STRTOL = re.compile(r"[ \t]*[+-]?(0[xX][0-9a-fA-F]+|0[0-7]*|[1-9][0-9]*)")


def _strtol(text):
    """C strtol(text, &end, 0): the leading number (decimal, 0x hex, 0 octal), or None."""
    m = _STRTOL.match(text)
    if m is None:
        return None
    digits = m.group(0).strip()
    sign = -1 if digits.startswith("-") else 1
    digits = digits.lstrip("+-")
    if digits[:2].lower() == "0x":
        return sign * int(digits, 16)
    return sign * int(digits, 8 if len(digits) > 1 and digits[0] == "0" else 10)


_OPERATORS = (">=", "<=", "!=", "=", "~", ">", "<")  # longest first, as glut_dstr.c reads them


def _parse_criteria(word, mask):
    """One display-string word -> (criteria, allow_double_as_single), or None if unknown."""
    cut = re.search(r"[=><!~]", word)
    if cut:
        op_text = word[cut.start():]
        op = next((o for o in _OPERATORS if op_text.startswith(o)), None)
        if op is None:  # a lone "!"
            return None
        value = _strtol(op_text[len(op):])
        if value is None:
            return None
        word = word[:cut.start()]
    else:
        op, value = None, 0

    def one(cap, default_op, default_value):
        return [(cap, op or default_op, value if op else default_value)]

    if word == "alpha":
        mask |= {"rgba", "alpha", "RGBA_MODE"}
        return one("alpha", GTE, 1), False
    if word in ("acc", "acca", "accum"):
        # "accum" is not a GLUT 3.7 word (GLUT ignores it); accepted here as "acc".
        cop, cval = (op, value) if op else (GTE, 8)
        crit = [("acred", cop, cval), ("acgreen", cop, cval), ("acblue", cop, cval)]
        crit.append(("acalpha", cop, cval) if word == "acca" else ("acalpha", MIN, 0))
        mask.add("acred")
        return crit, False
    if word == "auxbufs":
        mask.add("auxbufs")
        return one("auxbufs", MIN, 1), False
    if word in ("red", "green", "blue"):
        mask |= {"rgba", "RGBA_MODE"}
        return one(word, GTE, 1), False
    if word == "buffer":
        return one("bufsize", GTE, 1), False
    if word == "conformant":
        mask.add("conformant")
        return one("conformant", EQ, 1), False
    if word == "depth":
        mask.add("depth")
        return one("depth", GTE, 12), False
    if word == "double":
        mask.add("double")
        return one("double", EQ, 1), False
    if word == "index":
        mask |= {"rgba", "CI_MODE"}
        return [("rgba", EQ, 0), ("bufsize", op or GTE, value if op else 1)], False
    if word == "luminance":
        mask |= {"rgba", "RGBA_MODE", "LUMINANCE_MODE"}
        return [("rgba", EQ, 1), ("red", op or GTE, value if op else 1),
                ("green", EQ, 0), ("blue", EQ, 0)], False
    if word == "num":
        return ([("num", op, value)], False) if op else None
    if word in ("rgb", "rgba"):
        cop, cval = (op, value) if op else (GTE, 1)
        crit = [("rgba", EQ, 1), ("red", cop, cval), ("green", cop, cval), ("blue", cop, cval)]
        crit.append(("alpha", cop, cval) if word == "rgba" else ("alpha", MIN, 0))
        mask |= {"rgba", "RGBA_MODE"}
        return crit, False
    if word == "stencil":
        mask.add("stencil")
        return one("stencil", MIN, 1), False
    if word == "single":
        if op:
            return None
        mask.add("double")
        return [("double", EQ, 0)], True
    if word == "stereo":
        mask.add("stereo")
        return one("stereo", EQ, 1), False
    if word == "samples":
        mask.add("samples")
        return one("samples", LTE, 4), False
    if word == "slow":
        mask.add("slow")
        return one("slow", GTE, 0), False
    if word == "xvisual":
        if not op:
            return None
        mask.add("ALL")  # the program wants exactly that visual: no default criteria
        return [("xvisual", op, value)], False
    if word in ("xstaticgray", "xgrayscale", "xstaticcolor", "xpseudocolor", "xtruecolor",
                "xdirectcolor"):
        mask.add("xstaticgray")  # any visual class selected
        return one(word, EQ, 1), False
    return None


def _parse_mode_string(text):
    """The criteria list of a display string, with GLUT's defaults, in GLUT's order."""
    criteria = list(_REQUIRED_WINDOW_CRITERIA)
    mask = set(_REQUIRED_WINDOW_MASK)
    allow_double_as_single = False
    for word in text.replace("\t", " ").split():
        parsed = _parse_criteria(word, mask)
        if parsed is None:
            _warning(f"Unrecognized display string word: {word} (ignoring)")
            continue
        crit, single = parsed
        criteria += crit
        allow_double_as_single |= single

    def default(cap):
        return cap not in mask and "ALL" not in mask

    # Defaults: no accumulation, aux buffers, stereo, depth or stencil unless asked
    # (MIN 0 prefers the fewest bits); RGBA; single buffering (a double buffered visual
    # may stand in).
    if default("acred"):
        criteria += [("acred", MIN, 0), ("acgreen", MIN, 0), ("acblue", MIN, 0), ("acalpha", MIN, 0)]
    if default("auxbufs"):
        criteria.append(("auxbufs", MIN, 0))
    if default("rgba"):
        criteria += [("rgba", EQ, 1), ("red", GTE, 1), ("green", GTE, 1), ("blue", GTE, 1),
                     ("alpha", MIN, 0)]
        mask.add("RGBA_MODE")
    if default("xstaticgray"):
        if "RGBA_MODE" in mask:
            criteria.append(("xstaticgray" if "LUMINANCE_MODE" in mask else "xtruecolor", EQ, 1))
        if "CI_MODE" in mask:
            criteria.append(("xpseudocolor", EQ, 1))
    if default("stereo"):
        criteria.append(("stereo", EQ, 0))
    if default("double"):
        criteria.append(("double", EQ, 0))
        allow_double_as_single = True
    if default("depth"):
        criteria.append(("depth", MIN, 0))
    if default("stencil"):
        criteria.append(("stencil", MIN, 0))
    if default("level"):
        criteria.append(("level", EQ, 0))
    return criteria, allow_double_as_single


def _compare(op, fbvalue, cvalue):
    """(criterion met, score); a higher score is better (glut_dstr.c findMatch)."""
    if op == EQ:
        return fbvalue == cvalue, 1
    if op == NEQ:
        return fbvalue != cvalue, 1
    if op == LT:
        return fbvalue < cvalue, fbvalue - cvalue
    if op == GT:
        return fbvalue > cvalue, fbvalue - cvalue
    if op == LTE:
        return fbvalue <= cvalue, fbvalue - cvalue
    if op == GTE:
        return fbvalue >= cvalue, fbvalue - cvalue  # at least, more is better
    return fbvalue >= cvalue, cvalue - fbvalue  # MIN: at least, fewer is better


def find_match(visuals, criteria):
    """GLUT 3.7's findMatch: criteria compared lexicographically in order; first best wins."""
    found, best = None, [-32768] * len(criteria)
    numok = 1  # the "num" capability counts acceptable visuals from 1
    for v in visuals:
        better = worse = False
        scores = []
        for j, (cap, op, cvalue) in enumerate(criteria):
            ok, score = _compare(op, numok if cap == "num" else v.cap(cap), cvalue)
            scores.append(score)
            if ok:
                if better or score > best[j]:
                    better = True
                elif score < best[j]:
                    break
            elif cap == "num":
                worse = True
            else:
                break
        else:
            if better and not worse:
                found, best = v, scores
            numok += 1
    return found


def visual_for_string(text):
    """The visual glutInitDisplayString(text) gets, or None. Returns (visual, treat_as_single)."""
    criteria, allow_double_as_single = _parse_mode_string(text)
    found = find_match(VISUALS, criteria)
    if found is None and allow_double_as_single:
        # Look for a double buffered visual to use as a single buffered one.
        criteria = [("double", EQ, 1) if c == ("double", EQ, 0) else c for c in criteria]
        found = find_match(VISUALS, criteria)
        return found, found is not None
    return found, False


def _determine_visual():
    if _state.display_string is not None:
        return visual_for_string(_state.display_string)
    return visual_for_mode(_state.display_mode)
