"""The refusals of the package's Python functions in the extension's words
(python/arguments.h): TypeError "NAME: expected WHAT, got TYPE VALUE"."""


def wrong_type(name, expected, value):
    """TypeError 'NAME: expected EXPECTED, got TYPE REPR' ('got None' for None), the
    repr cut to 60 characters, as the extension raises it."""
    text = repr(value)
    got = "None" if value is None else f"{type(value).__name__} {text if len(text) <= 60 else text[:57] + '...'}"
    return TypeError(f"{name}: expected {expected}, got {got}")
