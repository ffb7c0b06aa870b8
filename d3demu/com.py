"""COM plumbing: reference counts and QueryInterface, HRESULTs instead of exceptions."""
from . import hresults as E


class Unknown:
    """IUnknown. Subclasses list the interfaces they answer to in `_interfaces`
    ({IID: callable returning the interface object}, filled by `interfaces()`)."""

    def __init__(self):
        self._refs = 1

    def interfaces(self):
        return {}

    def AddRef(self):
        self._refs += 1
        return self._refs

    def Release(self):
        self._refs = max(self._refs - 1, 0)
        return self._refs

    def QueryInterface(self, riid):
        make = self.interfaces().get(riid)
        if make is None:
            return E.E_NOINTERFACE, None
        obj = make()
        obj.AddRef() if obj is not self else self.AddRef()
        return E.S_OK, obj
