"""The package's one exception type."""


class GurdyError(Exception):
    """Any error this package reports to a user (a clear one-line message)."""
