"""List the functions of a package longer than a limit: ``python tools/long_functions.py [ROOT] [LIMIT] [--total]``.

Two counts per function: ``total``, from the ``def`` line to the last line (decorators left out, the
docstring in), and ``code``, the same without the docstring's lines. The list is sorted and filtered on
``code`` (on ``total`` with ``--total``); ROOT defaults to ``src/shiproll``, LIMIT to 80.
"""

import ast
import pathlib
import sys


def functions(root: pathlib.Path):
    """``(total, code, "path:line", qualified name)`` of every function under ``root``."""
    rows = []
    for path in sorted(root.rglob("*.py")):
        tree = ast.parse(path.read_text(), str(path))

        def walk(node, prefix=""):
            for child in ast.iter_child_nodes(node):
                if isinstance(child, (ast.FunctionDef, ast.AsyncFunctionDef)):
                    total = child.end_lineno - child.lineno + 1
                    first = child.body[0]
                    doc = (first.end_lineno - first.lineno + 1
                           if isinstance(first, ast.Expr) and isinstance(first.value, ast.Constant)
                           and isinstance(first.value.value, str) else 0)
                    rows.append((total, total - doc, f"{path}:{child.lineno}", prefix + child.name))
                    walk(child, prefix + child.name + ".")
                elif isinstance(child, ast.ClassDef):
                    walk(child, prefix + child.name + ".")
                else:
                    walk(child, prefix)

        walk(tree)
    return rows


def main(argv):
    args = [a for a in argv if not a.startswith("--")]
    root = pathlib.Path(args[0] if args else "src/shiproll")
    limit = int(args[1]) if len(args) > 1 else 80
    key = 0 if "--total" in argv else 1
    rows = sorted(functions(root), key=lambda r: (r[key], r[1 - key]), reverse=True)
    print(f"{'total':>5s} {'code':>5s}  name")
    for total, code, where, name in rows:
        if (total, code)[key] > limit:
            print(f"{total:5d} {code:5d}  {name:45s} {where}")


if __name__ == "__main__":
    main(sys.argv[1:])
