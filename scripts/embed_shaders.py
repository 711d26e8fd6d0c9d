#!/usr/bin/env python3
"""Embeds GLSL 450 shaders into a C++ source file at build time.

With --glslang, every SPIR-V variant listed in --variants (shaders/variants.json: per shader, axes of define
choices) is also compiled with glslangValidator for Vulkan and embedded next to the GLSL text, keyed by its sorted
defines. A compile error fails the build and names the shader and the variant's defines.

Each entry shader (.vert, .frag, .comp) has its `#include "file"` lines expanded recursively from the shader
root. Every expansion is bracketed by `#line N M` directives, where M is the index of the file in the shader's
source-file table, so a compiler message at "M:N" maps back to a file and line. Include cycles and missing files
are build errors that name the including file and line.
"""
import argparse
import concurrent.futures
import itertools
import json
import os
import pathlib
import re
import subprocess
import sys
import tempfile

INCLUDE = re.compile(r'^\s*#\s*include\s+"([^"]+)"\s*$')
VERSION = re.compile(r'^\s*#\s*version\b')
STAGES = {".vert": "Vertex", ".frag": "Fragment", ".comp": "Compute"}


class ShaderError(Exception):
    pass


def expand(root, rel, files, stack, out):
    path = root / rel
    if rel in stack:
        raise ShaderError(f"include cycle: {' -> '.join(stack + [rel])}")
    try:
        lines = path.read_text(encoding="utf-8").splitlines()
    except OSError as e:
        raise ShaderError(f"cannot read {rel}: {e.strerror}")
    if rel not in files:
        files.append(rel)
    index = files.index(rel)
    if stack:
        out.append(f"#line 1 {index}")
    for number, line in enumerate(lines, start=1):
        m = INCLUDE.match(line)
        if m:
            target = m.group(1)
            if not (root / target).is_file():
                raise ShaderError(f"{rel}:{number}: included file '{target}' not found under {root}")
            expand(root, target, files, stack + [rel], out)
            out.append(f"#line {number + 1} {index}")
        elif VERSION.match(line):
            if stack:
                raise ShaderError(f"{rel}:{number}: #version in an included file")
            out.append(line)
            out.append(f"#line {number + 1} {index}")
        else:
            out.append(line)
    return out


def expand_entry(root, rel):
    files = []
    out = expand(root, rel, files, [], [])
    if not out or not VERSION.match(out[0]):
        raise ShaderError(f"{rel}: the first line must be #version 450")
    return "\n".join(out) + "\n", files


def with_defines(text, defines):
    # As dermis::shaders::makeShaderDesc does: the defines go right after the #version line.
    first, rest = text.split("\n", 1)
    return first + "\n" + "".join(f"#define {d}\n" for d in defines) + rest


def variant_key(defines):
    # Order-independent, whitespace-normalised: "DERMIS_PCF_TAPS 4|DERMIS_SHADOWS 1".
    return "|".join(sorted(" ".join(d.split()) for d in defines))


def variants_of(manifest, rel):
    axes = manifest.get(rel)
    if not axes:
        return [[]]
    return [[d for choice in combo for d in choice] for combo in itertools.product(*axes)]


def compile_spirv(glslang, rel, stage, text, defines):
    suffix = {"Vertex": "vert", "Fragment": "frag", "Compute": "comp"}[stage]
    with tempfile.TemporaryDirectory() as tmp:
        out = os.path.join(tmp, "out.spv")
        proc = subprocess.run([glslang, "-V", "--target-env", "vulkan1.2", "--stdin", "-S", suffix, "-o", out],
                              input=with_defines(text, defines), capture_output=True, text=True)
        if proc.returncode != 0:
            raise ShaderError(f"{rel} [{variant_key(defines) or 'no defines'}]: glslangValidator failed:\n"
                              + proc.stdout + proc.stderr)
        data = pathlib.Path(out).read_bytes()
    return [int.from_bytes(data[i:i + 4], "little") for i in range(0, len(data), 4)]


def cpp_words(words):
    lines = []
    for i in range(0, len(words), 8):
        lines.append("    " + ", ".join(f"0x{w:08x}u" for w in words[i:i + 8]) + ",")
    return "\n".join(lines)


def cpp_string(text):
    # Raw string literals have a length limit in some compilers; split into chunks of ~8 KiB.
    chunks = [text[i:i + 8000] for i in range(0, len(text), 8000)] or [""]
    return "\n".join(f'R"dermis_glsl({c})dermis_glsl"' for c in chunks)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--root", required=True)
    ap.add_argument("--output", required=True)
    ap.add_argument("--namespace", default="dermis::shaders",
                    help="namespace of the generated all() (tests embed their own shaders)")
    ap.add_argument("--glslang", help="glslangValidator: also build the SPIR-V variants")
    ap.add_argument("--variants", help="the variant manifest (shaders/variants.json)")
    ap.add_argument("shaders", nargs="+", help="entry shaders, relative to --root")
    args = ap.parse_args()
    root = pathlib.Path(args.root)
    manifest = {}
    if args.variants:
        manifest = {k: v for k, v in json.loads(pathlib.Path(args.variants).read_text()).items()
                    if not k.startswith("//")}

    entries = []
    try:
        for rel in sorted(args.shaders):
            stage = STAGES.get(pathlib.Path(rel).suffix)
            if stage is None:
                raise ShaderError(f"{rel}: unknown shader stage (expected .vert, .frag or .comp)")
            text, files = expand_entry(root, rel)
            entries.append((rel, stage, text, files))
        unknown = sorted(set(manifest) - {rel for rel, _, _, _ in entries})
        if unknown:
            raise ShaderError(f"{args.variants}: no entry shader named {', '.join(unknown)}")
        spirv = {}
        if args.glslang:
            jobs = [(rel, stage, text, defines) for rel, stage, text, _ in entries
                    for defines in variants_of(manifest, rel)]
            with concurrent.futures.ThreadPoolExecutor(max_workers=os.cpu_count() or 2) as pool:
                results = list(pool.map(lambda j: compile_spirv(args.glslang, *j), jobs))
            for (rel, _, _, defines), words in zip(jobs, results):
                spirv.setdefault(rel, []).append((variant_key(defines), words))
    except ShaderError as e:
        print(f"embed_shaders: error: {e}", file=sys.stderr)
        return 1

    out = ["// Generated by scripts/embed_shaders.py from shaders/. Do not edit.",
           f'#include "dermis/shaders/embedded.h"', "", f"namespace {args.namespace} {{",
           "using dermis::shaders::EmbeddedShader;", "using dermis::shaders::SpirvVariant;", "namespace {"]
    for i, (rel, stage, text, files) in enumerate(entries):
        names = ", ".join(f'"{f}"' for f in files)
        out.append(f"const char* const kFiles{i}[] = {{{names}}};")
        out.append(f"const char kText{i}[] =\n{cpp_string(text)};")
        variants = spirv.get(rel, [])
        for j, (key, words) in enumerate(variants):
            out.append(f"const uint32_t kSpirv{i}_{j}[] = {{\n{cpp_words(words)}\n}};")
        if variants:
            entries_text = ", ".join(f'{{"{key}", kSpirv{i}_{j}, {len(words)}}}'
                                     for j, (key, words) in enumerate(variants))
            out.append(f"const SpirvVariant kVariants{i}[] = {{{entries_text}}};")
    out.append("const EmbeddedShader kShaders[] = {")
    for i, (rel, stage, text, files) in enumerate(entries):
        variants = f"kVariants{i}, {len(spirv[rel])}" if spirv.get(rel) else "nullptr, 0"
        out.append(f'    {{"{rel}", dermis::rhi::ShaderStage::{stage}, kText{i}, kFiles{i}, {len(files)}, {variants}}},')
    out += ["};", "}  // namespace", "",
            "std::span<const EmbeddedShader> all() { return kShaders; }", "",
            f"}}  // namespace {args.namespace}", ""]
    new = "\n".join(out)
    path = pathlib.Path(args.output)
    if not path.exists() or path.read_text() != new:
        path.write_text(new)
    return 0


if __name__ == "__main__":
    sys.exit(main())
