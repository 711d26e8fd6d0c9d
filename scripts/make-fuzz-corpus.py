#!/usr/bin/env python3
"""Writes the fuzzers' seed corpora (tests/fuzz/corpus/<target>/): tiny valid files made here from scratch, so
every one is ours and small enough to check in. Re-run after changing it; the output is deterministic.

gltf_import_fuzzer: a static textured triangle (.gltf with data URIs, and the same as .glb) and a skinned,
animated quad with an embedded PNG base colour and normal map.
image_decode_fuzzer: PNG (8-bit RGBA, 8-bit grey with gAMA, 16-bit RGB, palette), TGA (raw and RLE), EXR
(uncompressed half RGBA).
"""
import base64
import json
import pathlib
import struct
import zlib

ROOT = pathlib.Path(__file__).resolve().parent.parent / "tests" / "fuzz" / "corpus"


# ---- images ----

def png(width, height, color_type, bit_depth, rows, extra_chunks=()):
    def chunk(kind, data):
        return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data))
    raw = b"".join(b"\x00" + row for row in rows)
    out = b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, bit_depth, color_type, 0, 0, 0))
    for kind, data in extra_chunks:
        out += chunk(kind, data)
    return out + chunk(b"IDAT", zlib.compress(raw, 9)) + chunk(b"IEND", b"")


def png_rgba8(width=4, height=4):
    rows = [bytes(v for x in range(width) for v in (x * 60, y * 60, 128, 255 - x * 10)) for y in range(height)]
    return png(width, height, 6, 8, rows)


def tga(width, height, rle):
    header = struct.pack("<BBBHHBHHHHBB", 0, 0, 10 if rle else 2, 0, 0, 0, 0, 0, width, height, 24, 0x20)
    pixels = [bytes((x * 80, y * 80, 200)) for y in range(height) for x in range(width)]
    if not rle:
        return header + b"".join(pixels)
    body = b""
    for y in range(height):  # one run packet of the row's first pixel, then a raw packet of the rest
        row = pixels[y * width:(y + 1) * width]
        body += bytes((0x80 | 0,)) + row[0] + bytes((width - 2,)) + b"".join(row[1:])
    return header + body


def half(value):
    return struct.pack("<e", value)


def exr_half_rgba(width=2, height=2):
    def attribute(name, kind, data):
        return name.encode() + b"\0" + kind.encode() + b"\0" + struct.pack("<i", len(data)) + data
    channels = b"".join(c.encode() + b"\0" + struct.pack("<iB3xii", 1, 0, 1, 1) for c in "ABGR") + b"\0"
    header = b"\x76\x2f\x31\x01" + struct.pack("<I", 2)
    header += attribute("channels", "chlist", channels)
    header += attribute("compression", "compression", b"\0")
    header += attribute("dataWindow", "box2i", struct.pack("<iiii", 0, 0, width - 1, height - 1))
    header += attribute("displayWindow", "box2i", struct.pack("<iiii", 0, 0, width - 1, height - 1))
    header += attribute("lineOrder", "lineOrder", b"\0")
    header += attribute("pixelAspectRatio", "float", struct.pack("<f", 1.0))
    header += attribute("screenWindowCenter", "v2f", struct.pack("<ff", 0.0, 0.0))
    header += attribute("screenWindowWidth", "float", struct.pack("<f", 1.0))
    header += b"\0"
    lines = []
    for y in range(height):
        data = b""
        for channel in "ABGR":  # channels in name order, each a row of halves
            for x in range(width):
                data += half({"A": 1.0, "B": 0.25, "G": y * 0.5, "R": x * 2.0}[channel])
        lines.append(struct.pack("<ii", y, len(data)) + data)
    offset = len(header) + 8 * height
    table = b""
    for line in lines:
        table += struct.pack("<Q", offset)
        offset += len(line)
    return header + table + b"".join(lines)


def images():
    grey_rows = [bytes((x * 85 for x in range(4))) for _ in range(4)]
    rgb16_rows = [b"".join(struct.pack(">HHH", x * 20000, y * 20000, 40000) for x in range(3)) for y in range(2)]
    palette_rows = [bytes((0x01, 0x23)) for _ in range(2)]  # 4-bit indices, 4 pixels a row
    return {
        "rgba8.png": png_rgba8(),
        "grey_gamma.png": png(4, 4, 0, 8, grey_rows, [(b"gAMA", struct.pack(">I", 45455))]),
        "rgb16.png": png(3, 2, 2, 16, rgb16_rows),
        "palette4.png": png(4, 2, 3, 4, palette_rows,
                            [(b"PLTE", bytes((0, 0, 0, 255, 0, 0, 0, 255, 0, 0, 0, 255)))]),
        "raw.tga": tga(3, 2, rle=False),
        "rle.tga": tga(4, 2, rle=True),
        "half_rgba.exr": exr_half_rgba(),
    }


# ---- glTF ----

def data_uri(mime, data):
    return "data:" + mime + ";base64," + base64.b64encode(data).decode()


def packed(*arrays):
    """Concatenates (format, values) arrays 4-byte aligned; returns the bytes and each array's (offset, length)."""
    blob, views = b"", []
    for fmt, values in arrays:
        data = struct.pack("<" + fmt * len(values), *values)
        views.append((len(blob), len(data)))
        blob += data + b"\0" * (-len(data) % 4)
    return blob, views


def triangle(buffer_uri):
    positions = [0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0, 0.0]
    uvs = [0.0, 0.0, 1.0, 0.0, 0.0, 1.0]
    blob, views = packed(("f", positions), ("f", uvs), ("H", [0, 1, 2]))
    doc = {
        "asset": {"version": "2.0", "generator": "dermis make-fuzz-corpus"},
        "scene": 0, "scenes": [{"nodes": [0]}], "nodes": [{"mesh": 0}],
        "meshes": [{"primitives": [{"attributes": {"POSITION": 0, "TEXCOORD_0": 1}, "indices": 2, "material": 0}]}],
        "materials": [{"pbrMetallicRoughness": {"baseColorFactor": [0.8, 0.6, 0.5, 1.0]}}],
        "buffers": [{"byteLength": len(blob)} | ({"uri": buffer_uri(blob)} if buffer_uri else {})],
        "bufferViews": [{"buffer": 0, "byteOffset": o, "byteLength": n} for o, n in views],
        "accessors": [
            {"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3", "min": [0, 0, 0], "max": [1, 1, 0]},
            {"bufferView": 1, "componentType": 5126, "count": 3, "type": "VEC2"},
            {"bufferView": 2, "componentType": 5123, "count": 3, "type": "SCALAR"},
        ],
    }
    return doc, blob


def skinned_quad():
    positions = [-1.0, 0.0, 0.0, 1.0, 0.0, 0.0, -1.0, 2.0, 0.0, 1.0, 2.0, 0.0]
    normals = [0.0, 0.0, 1.0] * 4
    uvs = [0.0, 0.0, 1.0, 0.0, 0.0, 1.0, 1.0, 1.0]
    joints = [0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0]
    weights = [1.0, 0.0, 0.0, 0.0] * 2 + [0.5, 0.5, 0.0, 0.0] * 2
    indices = [0, 1, 2, 2, 1, 3]
    inverse_binds = [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1] + [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, -1, 0, 1]
    times = [0.0, 1.0]
    rotations = [0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.38268343, 0.92387953]
    blob, views = packed(("f", positions), ("f", normals), ("f", uvs), ("B", joints), ("f", weights),
                         ("H", indices), ("f", inverse_binds), ("f", times), ("f", rotations))
    normal_map = png(2, 2, 2, 8, [bytes((128, 128, 255, 140, 128, 250)), bytes((128, 140, 250, 128, 128, 255))])
    doc = {
        "asset": {"version": "2.0", "generator": "dermis make-fuzz-corpus"},
        "scene": 0, "scenes": [{"nodes": [0, 1]}],
        "nodes": [{"name": "root", "children": [2]}, {"name": "skinned", "mesh": 0, "skin": 0},
                  {"name": "tip", "translation": [0.0, 1.0, 0.0]}],
        "skins": [{"joints": [0, 2], "inverseBindMatrices": 6}],
        "meshes": [{"primitives": [{"attributes": {"POSITION": 0, "NORMAL": 1, "TEXCOORD_0": 2, "JOINTS_0": 3,
                                                   "WEIGHTS_0": 4}, "indices": 5, "material": 0}]}],
        "materials": [{"pbrMetallicRoughness": {"baseColorTexture": {"index": 0}}, "normalTexture": {"index": 1},
                       "extras": {"dermis": {"specularExponent": 40.0}}}],
        "textures": [{"source": 0}, {"source": 1}],
        "images": [{"uri": data_uri("image/png", png_rgba8(2, 2))}, {"uri": data_uri("image/png", normal_map)}],
        "animations": [{"channels": [{"sampler": 0, "target": {"node": 2, "path": "rotation"}}],
                        "samplers": [{"input": 7, "output": 8, "interpolation": "LINEAR"}]}],
        "buffers": [{"byteLength": len(blob), "uri": data_uri("application/octet-stream", blob)}],
        "bufferViews": [{"buffer": 0, "byteOffset": o, "byteLength": n} for o, n in views],
        "accessors": [
            {"bufferView": 0, "componentType": 5126, "count": 4, "type": "VEC3", "min": [-1, 0, 0], "max": [1, 2, 0]},
            {"bufferView": 1, "componentType": 5126, "count": 4, "type": "VEC3"},
            {"bufferView": 2, "componentType": 5126, "count": 4, "type": "VEC2"},
            {"bufferView": 3, "componentType": 5121, "count": 4, "type": "VEC4"},
            {"bufferView": 4, "componentType": 5126, "count": 4, "type": "VEC4"},
            {"bufferView": 5, "componentType": 5123, "count": 6, "type": "SCALAR"},
            {"bufferView": 6, "componentType": 5126, "count": 2, "type": "MAT4"},
            {"bufferView": 7, "componentType": 5126, "count": 2, "type": "SCALAR", "min": [0.0], "max": [1.0]},
            {"bufferView": 8, "componentType": 5126, "count": 2, "type": "VEC4"},
        ],
    }
    return doc


def glb(doc, blob):
    text = json.dumps(doc, separators=(",", ":")).encode()
    text += b" " * (-len(text) % 4)
    blob += b"\0" * (-len(blob) % 4)
    chunks = struct.pack("<I4s", len(text), b"JSON") + text + struct.pack("<I4s", len(blob), b"BIN\0") + blob
    return struct.pack("<4sII", b"glTF", 2, 12 + len(chunks)) + chunks


def deeply_nested(doc, depth=16000):
    """The triangle with `depth` nested arrays as its asset's extras (issue 18: overflowed tinygltf's stack)."""
    text = json.dumps(doc, indent=1)
    return text.replace('"asset": {', '"asset": {"extras": ' + "[" * depth + "]" * depth + ",", 1).encode()


def gltfs():
    embedded, _ = triangle(lambda blob: data_uri("application/octet-stream", blob))
    binary_doc, blob = triangle(None)
    return {
        "regression_deep_nesting.gltf": deeply_nested(embedded),
        "triangle.gltf": json.dumps(embedded, indent=1).encode(),
        "triangle.glb": glb(binary_doc, blob),
        "skinned_quad.gltf": json.dumps(skinned_quad(), indent=1).encode(),
    }


def main():
    for target, files in (("gltf_import_fuzzer", gltfs()), ("image_decode_fuzzer", images())):
        directory = ROOT / target
        directory.mkdir(parents=True, exist_ok=True)
        for name, data in files.items():
            (directory / name).write_bytes(data)
            print(f"{directory / name}: {len(data)} bytes")


if __name__ == "__main__":
    main()
