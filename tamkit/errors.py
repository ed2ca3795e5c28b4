"""Exceptions shared across tamkit."""


class UserError(Exception):
    """A problem the user caused and can fix (bad option, unreadable file, …).

    The command line prints its message as one line and exits with status 2.
    """
