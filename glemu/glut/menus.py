"""Pop-up menus: creating and editing them, attaching them to mouse buttons."""
from .state import _current_menu, _current_window, _free_slot, _state, _text, _warning


class _Menu:
    def __init__(self, num, func):
        self.num = num
        self.func = func
        self.items = []  # [label, value, is_submenu]


def glutCreateMenu(func):
    slot = _free_slot(_state.menus)
    menu = _Menu(slot + 1, func)
    _state.menus[slot] = menu
    _state.current_menu = menu
    return menu.num


def _menu_by_id(menu):
    if 1 <= int(menu) <= len(_state.menus):
        return _state.menus[int(menu) - 1]
    return None


def glutDestroyMenu(menu):
    m = _menu_by_id(menu)
    if m is None:
        _warning("glutDestroyMenu attempted on bogus menu.")
        return
    _state.menus[m.num - 1] = None
    if _state.current_menu is m:
        _state.current_menu = None


def glutSetMenu(menu):
    m = _menu_by_id(menu)
    if m is None:
        _warning("glutSetMenu attempted on bogus menu.")
        return
    _state.current_menu = m


def glutGetMenu():
    return _state.current_menu.num if _state.current_menu is not None else 0


def glutAddMenuEntry(label, value):
    _current_menu("glutAddMenuEntry").items.append([_text(label), int(value), False])


def glutAddSubMenu(label, submenu):
    _current_menu("glutAddSubMenu").items.append([_text(label), int(submenu), True])


def _menu_item(call, item):
    menu = _current_menu(call)
    if not 1 <= int(item) <= len(menu.items):
        _warning(f"Current menu has no {int(item)} item.")
        return None, None
    return menu, int(item) - 1


def glutChangeToMenuEntry(item, label, value):
    menu, i = _menu_item("glutChangeToMenuEntry", item)
    if menu is not None:
        menu.items[i] = [_text(label), int(value), False]


def glutChangeToSubMenu(item, label, submenu):
    menu, i = _menu_item("glutChangeToSubMenu", item)
    if menu is not None:
        menu.items[i] = [_text(label), int(submenu), True]


def glutRemoveMenuItem(item):
    menu, i = _menu_item("glutRemoveMenuItem", item)
    if menu is not None:
        del menu.items[i]


def glutAttachMenu(button):
    win = _current_window("glutAttachMenu")
    win.menus[int(button)] = _current_menu("glutAttachMenu").num


def glutDetachMenu(button):
    _current_window("glutDetachMenu").menus.pop(int(button), None)


def _find_menu_item(menu, wanted, seen=()):
    for label, value, is_sub in menu.items:
        if is_sub:
            sub = _menu_by_id(value)
            if sub is not None and sub.num not in seen:
                hit = _find_menu_item(sub, wanted, seen + (menu.num,))
                if hit:
                    return hit
        elif (value == wanted) if isinstance(wanted, int) else (label == wanted):
            return menu, value
    return None


__all__ = [n for n in dir() if n.startswith("glut")]
