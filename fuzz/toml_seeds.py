"""Writes the long seed files of fuzz_toml_prescan into DIR: nesting far deeper than the
pre-scan allows (a dotted key, a header, arrays, inline tables), the deepest file it lets
through, and each way a string can close followed by a dotted key of 35,000 parts (once,
and on 4,000 lines before the key), so that one mutation of a string's delimiters is
enough to test whether the pre-scan can be made to miss the key (issue 22: `q = \"\"\"a\"\"\"\"` hid it). Usage: toml_seeds.py DIR"""
import pathlib
import sys

DEEP = 35000  # parts or levels: far past the pre-scan's 64, enough to overflow toml++'s stack
LIMIT = 64    # kMaxTomlDepth (core/toml_depth.h)
LINES = 4000  # of strings before a deep key

CLOSINGS = ['"a"', '"a\\\\"', '"a\\""', "'a'", "'a\\'", '"""a"""', '"""a""""', '"""a"""""',
            '"""a\\""""', "'''a'''", "'''a''''", "'''a'''''", '""', "''", '""""""', "''''''"]


def dotted(parts):
    return ".".join(["a"] * parts)


def main(directory):
    out = pathlib.Path(directory)
    out.mkdir(parents=True, exist_ok=True)
    seeds = {
        "deep-key": dotted(DEEP) + " = 1\n",
        "deep-header": "[" + dotted(DEEP) + "]\n",
        "deep-arrays": "x = " + "[" * DEEP + "\n",
        "deep-tables": "x = " + "{ a = " * DEEP + "\n",
        "deepest-passing": "[" + dotted(LIMIT) + "]\n" + dotted(LIMIT) + " = " + ("{ " + dotted(LIMIT) + " = ") * (LIMIT - 1)
        + "1" + "}" * (LIMIT - 1) + "\n",
    }
    for i, closing in enumerate(CLOSINGS):
        seeds["closing-%02d" % i] = "s = " + closing + "\n" + dotted(DEEP) + " = 1\n"
        # Most of the file strings of that form: a mutation at a random place is likely
        # to change how one of them closes.
        seeds["closings-%02d" % i] = "".join("s%d = %s\n" % (k, closing) for k in range(LINES)) + dotted(DEEP) + " = 1\n"
    for name, text in seeds.items():
        (out / ("seed-" + name + ".toml")).write_text(text)


if __name__ == "__main__":
    main(sys.argv[1])
