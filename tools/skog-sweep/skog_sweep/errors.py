"""The two kinds of failure the tool reports, each as one line."""


class SweepError(Exception):
    """A bad input or a failed step: exit status 1."""


class UsageError(Exception):
    """A bad command line: exit status 2."""


def at(path, line, section, key, message):
    """The error of a sweep file, naming file, line, section and key, as
    skog-sim's machine-file errors do."""
    where = f"{path}:{line}: "
    if section:
        where += f"[{section}]: "
    if key:
        where += f"{key}: "
    return SweepError(where + message)
