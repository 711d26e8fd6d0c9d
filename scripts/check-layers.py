#!/usr/bin/env python3
"""Checks that the plugin's sources include only down the layers, and prints every include that runs back up.
Exits 1 when any is found.

    scripts/check-layers.py            # src/ of this checkout
    scripts/check-layers.py path/src   # another tree's src/

The layers, lowest first; a file may include its own layer and any below it, and the public headers
(include/dermis) from anywhere:

    model     CPU data and maths (meshes, lights, profiles, kernels, skeletons); subdiv sits with it
    gpu       GPU-side data the passes stand on (uniform blocks, meshes, materials, shader cache)
    graph     the frame-graph interface the passes implement (FramePass, facts, resource fitter)
    passes    one file per pass, and the character they draw
    renderer  the plan, the frame, the list of passes, dermis::Renderer
    image, import  the asset libraries, beside each other above the runtime
"""
import argparse
import pathlib
import re
import sys

LAYERS = {
    "model": 0,
    "subdiv": 0,
    "gpu": 1,
    "graph": 2,
    "passes": 3,
    "renderer": 4,
    "image": 5,
    "import": 5,
}
INCLUDE = re.compile(r'^\s*#\s*include\s*"([^"]+)"', re.MULTILINE)
SOURCES = {".h", ".hpp", ".cpp", ".inl"}


def layer_of(src, path):
    """The layer a path under src/ belongs to, or None outside every layer."""
    try:
        top = path.resolve().relative_to(src.resolve()).parts[0]
    except (ValueError, IndexError):
        return None
    return top if top in LAYERS else None


def included_layer(src, source, name):
    """The layer of an include: a path relative to the including file, else to src/; None for the public
    headers and anything outside src/."""
    beside = source.parent / name
    if beside.is_file():
        return layer_of(src, beside)
    if (src / name).is_file() or name.split("/")[0] in LAYERS:
        return layer_of(src, src / name)
    return None


def upward_includes(src):
    for source in sorted(p for p in src.rglob("*") if p.suffix in SOURCES and p.is_file()):
        own = layer_of(src, source)
        if own is None:
            continue
        text = source.read_text(encoding="utf-8", errors="replace")
        for match in INCLUDE.finditer(text):
            target = included_layer(src, source, match.group(1))
            if target is not None and LAYERS[target] > LAYERS[own]:
                line = text.count("\n", 0, match.start()) + 1
                yield source.relative_to(src.parent), line, own, target, match.group(1)


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("src", nargs="?", default=str(pathlib.Path(__file__).resolve().parent.parent / "src"))
    args = parser.parse_args()
    src = pathlib.Path(args.src)
    if not src.is_dir():
        print(f"check-layers: no directory {src}", file=sys.stderr)
        return 2
    found = list(upward_includes(src))
    for path, line, own, target, name in found:
        print(f"{path}:{line}: {own} includes {target}: \"{name}\"")
    if found:
        print(f"{len(found)} include(s) run back up the layers", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
