"""Errors of libskog as Python exceptions.

Every fallible call raises a SkogError (or a subclass by code) whose
message is the library's own, which names the file, line and key where
there is one; .code is the library's code (SKOG_E*)."""
from ._lib import lib

OK, NOHIT = 0, 1
EINVAL, ENOMEM, EIO, EFORMAT, EOUTSIDE, ERANGE, EKEY, EUNSUPPORTED, ECALLBACK = range(-1, -10, -1)


class SkogError(Exception):
    """A libskog call failed; .code is its SKOG_E* code, str() its message."""

    def __init__(self, code, message):
        self.code = code
        self.message = message or lib.skog_strerror(code).decode()
        super().__init__(self.message)


class InvalidArgumentError(SkogError, ValueError):
    """SKOG_EINVAL: NULL, NaN, infinite or badly sized argument."""


class SkogIOError(SkogError, OSError):
    """SKOG_EIO: a file could not be opened, read or written."""


class FormatError(SkogError, ValueError):
    """SKOG_EFORMAT: a file is malformed, truncated or inconsistent."""


class RangeError(SkogError, ValueError):
    """SKOG_ERANGE: a value is out of its allowed range."""


class UnknownKeyError(SkogError, KeyError):
    """SKOG_EKEY: unknown or missing key."""

    def __str__(self):  # KeyError would quote the message
        return self.message


class UnsupportedError(SkogError):
    """SKOG_EUNSUPPORTED: a valid request this object does not serve."""


_BY_CODE = {EINVAL: InvalidArgumentError, EIO: SkogIOError, EFORMAT: FormatError,
            ERANGE: RangeError, EKEY: UnknownKeyError, EUNSUPPORTED: UnsupportedError}


def raise_for(code, err=None, what=""):
    """Raises the exception for a negative code; err: the filled skog_error."""
    if code >= 0:
        return code
    message = err.message.decode(errors="replace") if err is not None and err.message else ""
    if not message:
        message = (what + ": " if what else "") + lib.skog_strerror(code).decode()
    raise _BY_CODE.get(code, SkogError)(code, message)
