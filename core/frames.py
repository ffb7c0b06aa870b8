"""Writing captured frames: the output path pattern and the PNG file, shared by both façades."""
import os


def frame_path(pattern, window, index):
    """The PNG path of frame `index` of window `window`, or None when pattern is None.

    A `%d`-style field or `{frame}` takes the frame number, `{window}` the window number;
    windows other than 1 get `_w<n>` before the extension when the pattern does not name them.
    """
    if pattern is None:
        return None
    if "{" in pattern:
        path = pattern.format(frame=index, window=window)
    elif "%" in pattern:
        path = pattern % index
    else:
        path = pattern
    if window != 1 and "{window}" not in pattern:
        root, ext = os.path.splitext(path)
        path = f"{root}_w{window}{ext}"
    return path


def write_png(path, rgba):
    """An RGB PNG of an (h, w, 4) uint8 picture, top row first (a screen shows no alpha)."""
    from PIL import Image
    directory = os.path.dirname(path)
    if directory:
        os.makedirs(directory, exist_ok=True)
    Image.fromarray(rgba[..., :3].copy(), "RGB").save(path)


def report(prefix, paths, quiet):
    """One line on stderr naming the files written (nothing when quiet or none)."""
    import sys
    if quiet or not paths:
        return
    unique = list(dict.fromkeys(paths))
    shown = unique[0] if len(unique) == 1 else f"{unique[0]} .. {unique[-1]} ({len(unique)} files)"
    sys.stderr.write(f"{prefix}: wrote {shown}\n")
