#!/usr/bin/python3
"""Checks that popsim's layers only include downwards (docs/architecture.md, "Layers").

usage: tools/check_layers.py [ROOT]   (ROOT: the repository, default the one holding this file)

Every header under ROOT/include/popsim/<layer>/ and every source under ROOT/src/popsim/<layer>/
may include popsim headers of its own layer and of the layers below it only; headers in a
layer's detail/ folder are that layer's internals and may not be included by other layers. The
command line (src/cli) may include any layer's public headers. Tests and benchmarks are not
checked (they may reach into internals on purpose). Prints every violation as
FILE:LINE: LAYER includes HEADER (...), and exits 1 if there is one, 2 on bad usage.
"""
import re
import sys
from pathlib import Path

# Each layer with the layers it builds on directly; what they build on is allowed too.
LAYERS = {
    "core": [],
    "model": ["core"],
    "analysis": ["model"],
    "meanfield": ["analysis"],
    "agents": ["analysis"],
    "ensemble": ["agents"],
    "validate": ["ensemble", "meanfield"],
    "control": ["meanfield"],
    "tuning": ["validate", "control"],
    "scenario": ["tuning"],
    "io": ["scenario"],
    "cli": ["io"],
    "python": ["io"],
}
INCLUDE = re.compile(r'^\s*#\s*include\s+"popsim/([^/"]+)/([^"]*)"')


def below(layer):
    """The layers `layer` may include: itself and everything it builds on."""
    allowed, todo = set(), [layer]
    while todo:
        current = todo.pop()
        if current not in allowed:
            allowed.add(current)
            todo.extend(LAYERS[current])
    return allowed


def files_of(root):
    """(layer, path) for every C++ file of the library, the command line and the Python
    module."""
    for base in (root / "include" / "popsim", root / "src" / "popsim"):
        if not base.is_dir():
            continue
        for folder in sorted(base.iterdir()):
            if folder.is_dir():
                for path in sorted(folder.rglob("*")):
                    if path.suffix in (".hpp", ".cpp", ".h"):
                        yield folder.name, path
    for top in ("cli", "python"):  # the program and the Python module: one folder each
        folder = root / "src" / top
        if folder.is_dir():
            for path in sorted(folder.glob("*.[ch]pp")):
                yield top, path


def violations(root):
    found = []
    for layer, path in files_of(root):
        if layer not in LAYERS:
            found.append(f"{path}: folder '{layer}' is not a layer (known: {', '.join(LAYERS)})")
            continue
        allowed = below(layer)
        for number, line in enumerate(path.read_text(errors="replace").splitlines(), 1):
            match = INCLUDE.match(line)
            if not match:
                continue
            target, rest = match.groups()
            header = f"popsim/{target}/{rest}"
            if target not in LAYERS:
                found.append(f"{path}:{number}: {layer} includes {header}, which is in no layer")
            elif target not in allowed:
                found.append(f"{path}:{number}: {layer} includes {header} from the layer "
                             f"above it '{target}' (allowed: {', '.join(sorted(allowed))})")
            elif target != layer and (rest.startswith("detail/") or "/detail/" in rest):
                found.append(f"{path}:{number}: {layer} includes {header}, an internal header "
                             f"of '{target}'")
    return found


def main(argv):
    if len(argv) > 2 or (len(argv) == 2 and argv[1] in ("-h", "--help")):
        print(__doc__.strip(), file=sys.stderr if len(argv) > 2 else sys.stdout)
        return 2 if len(argv) > 2 else 0
    root = Path(argv[1]) if len(argv) == 2 else Path(__file__).resolve().parent.parent
    if not (root / "include" / "popsim").is_dir():
        print(f"check_layers.py: {root} has no include/popsim folder", file=sys.stderr)
        return 2
    found = violations(root)
    for line in found:
        print(line)
    if found:
        print(f"check_layers.py: {len(found)} include(s) against the layer order", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
