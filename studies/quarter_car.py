"""Placeholder: the quarter_car studies are being written (see the open issues)."""


def figures() -> dict:
    """Figure name -> builder taking the output path."""
    return {}
