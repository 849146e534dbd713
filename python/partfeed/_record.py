"""Read-only views of the library's JSON reports: every key of a JSON object
is an attribute (and an item) with the same value, recursively."""

from collections.abc import Mapping


def _frozen(value):
    if isinstance(value, dict):
        return Record(value)
    if isinstance(value, list):
        return tuple(_frozen(v) for v in value)
    return value


def _thawed(value):
    if isinstance(value, Record):
        return {k: _thawed(v) for k, v in value.items()}
    if isinstance(value, tuple):
        return [_thawed(v) for v in value]
    return value


class Record(Mapping):
    """A JSON object, read-only: ``record.key`` and ``record["key"]`` give the
    value of ``"key"``; nested objects are Records, lists are tuples, numbers,
    strings, booleans and null are the ``float``/``int``, ``str``, ``bool``
    and ``None`` that ``json.loads`` gives. ``to_dict()`` gives a plain,
    mutable copy with lists, and a Record compares equal to a dict equal to
    that copy."""

    __slots__ = ("_fields",)

    def __init__(self, fields):
        object.__setattr__(self, "_fields", {key: _frozen(value) for key, value in fields.items()})

    def __getattr__(self, name):
        # Only called when normal lookup fails. Private names are never fields,
        # and _fields itself is not set yet while an instance is being copied.
        if name.startswith("_"):
            raise AttributeError(name)
        try:
            return self._fields[name]
        except KeyError:
            raise AttributeError(
                f"{type(self).__name__} has no field {name!r}; its fields are {', '.join(self._fields)}") from None

    def __setattr__(self, name, value):
        raise AttributeError(f"{type(self).__name__} is read-only")

    def __delattr__(self, name):
        raise AttributeError(f"{type(self).__name__} is read-only")

    def __getitem__(self, key):
        return self._fields[key]

    def __iter__(self):
        return iter(self._fields)

    def __len__(self):
        return len(self._fields)

    def __dir__(self):
        return sorted(set(super().__dir__()) | set(self._fields))

    def __repr__(self):
        fields = ", ".join(f"{key}={value!r}" for key, value in self._fields.items())
        return f"{type(self).__name__}({fields})"

    def __eq__(self, other):
        if isinstance(other, Record):
            return self._fields == other._fields
        if isinstance(other, Mapping):
            return self.to_dict() == dict(other)
        return NotImplemented

    __hash__ = None

    # Immutable: a copy may be the record itself.
    def __copy__(self):
        return self

    def __deepcopy__(self, memo):
        return self

    def __reduce__(self):
        return Record, (self.to_dict(),)

    def to_dict(self):
        """The fields as plain JSON data (dicts and lists), a fresh copy."""
        return _thawed(self)
