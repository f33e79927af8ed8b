#!/usr/bin/env python3
"""Writes the seed corpora of fuzz/corpus/ that are not images from
stb_image_write (make_image_seeds.c): shader token streams (hand-encoded
from the D3D9 bytecode format: version token, instruction tokens with the
length in bits 24-27, register tokens, end token 0x0000FFFF), DDS files
(the DDS_HEADER layout) and vertex-declaration/draw inputs.
Usage: python3 fuzz/make_seeds.py fuzz/corpus"""
import os
import random
import struct
import sys

out = sys.argv[1] if len(sys.argv) > 1 else "corpus"


def write(sub, name, data):
    os.makedirs(os.path.join(out, sub), exist_ok=True)
    with open(os.path.join(out, sub, name), "wb") as f:
        f.write(data)


def tokens(*values):
    return b"".join(struct.pack("<I", v & 0xFFFFFFFF) for v in values)


def f32(x):
    return struct.unpack("<I", struct.pack("<f", x))[0]


END = 0x0000FFFF
# vs_2_0: dcl_position v0; dcl_color v1; dcl_texcoord v2; def c4; dp4 oPos.x..w, v0, c0..c3; mul oD0, v1, c4; mov oT0, v2
write("shader_bytecode", "vs_2_0_transform", tokens(
    0xFFFE0200,
    0x0200001F, 0x80000000, 0x900F0000,
    0x0200001F, 0x8000000A, 0x900F0001,
    0x0200001F, 0x80000005, 0x900F0002,
    0x05000051, 0xA00F0004, f32(1.0), f32(0.5), f32(0.25), f32(1.0),
    0x03000009, 0xC0010000, 0x90E40000, 0xA0E40000,
    0x03000009, 0xC0020000, 0x90E40000, 0xA0E40001,
    0x03000009, 0xC0040000, 0x90E40000, 0xA0E40002,
    0x03000009, 0xC0080000, 0x90E40000, 0xA0E40003,
    0x03000005, 0xD00F0000, 0x90E40001, 0xA0E40004,
    0x02000001, 0xE00F0000, 0x90E40002,
    END))
# ps_2_0: dcl t0; dcl_2d s0; texld r0, t0, s0; mul r0, r0, c0; mov oC0, r0
write("shader_bytecode", "ps_2_0_texture", tokens(
    0xFFFF0200,
    0x0200001F, 0x80000000, 0xB00F0000,
    0x0200001F, 0x90000000, 0xA00F0800,
    0x03000042, 0x800F0000, 0xB0E40000, 0xA0E40800,
    0x03000005, 0x800F0000, 0x80E40000, 0xA0E40000,
    0x02000001, 0x800F0800, 0x80E40000,
    END))
# vs_1_1: dcl_position v0; m4x4 oPos, v0, c0; mov oD0, c4 (1.x: no length field)
write("shader_bytecode", "vs_1_1_m4x4", tokens(
    0xFFFE0101,
    0x0000001F, 0x80000000, 0x900F0000,
    0x00000014, 0xC00F0000, 0x90E40000, 0xA0E40000,
    0x00000001, 0xD00F0000, 0xA0E40004,
    END))
# ps_1_1: tex t0; mul r0, t0, c0
write("shader_bytecode", "ps_1_1_tex", tokens(
    0xFFFF0101,
    0x00000042, 0xB00F0000,
    0x00000005, 0x800F0000, 0xB0E40000, 0xA0E40000,
    END))
# vs_3_0: dcl_position v0; dcl_position o0; dcl_texcoord o1; mov o0, v0; mov o1, v0
write("shader_bytecode", "vs_3_0_outputs", tokens(
    0xFFFE0300,
    0x0200001F, 0x80000000, 0x900F0000,
    0x0200001F, 0x80000000, 0xE00F0000,
    0x0200001F, 0x80000005, 0xE00F0001,
    0x02000001, 0xE00F0000, 0x90E40000,
    0x02000001, 0xE00F0001, 0x90E40000,
    END))
# ps_3_0: def c1; defi i0; loop aL, i0; add r0, r0, c1; endloop; mov oC0, r0
write("shader_bytecode", "ps_3_0_loop", tokens(
    0xFFFF0300,
    0x05000051, 0xA00F0001, f32(0.1), f32(0.2), f32(0.3), f32(0.0),
    0x05000030, 0xF00F0000, 4, 0, 1, 0,
    0x02000001, 0x800F0000, 0xA0E40001,
    0x0200001B, 0xF0E40800, 0xF0E40000,
    0x03000002, 0x800F0000, 0x80E40000, 0xA0E40001,
    0x0000001D,
    0x02000001, 0x800F0800, 0x80E40000,
    END))
# A comment block before the code.
write("shader_bytecode", "ps_2_0_comment", tokens(
    0xFFFF0200, 0x0002FFFE, 0x41424344, 0x00000000,
    0x02000001, 0x800F0800, 0xA0E40000, END))


def dds(width, height, flags=0, depth=0, mips=0, pf_flags=0x41, fourcc=0, bits=32,
        masks=(0xFF0000, 0xFF00, 0xFF, 0xFF000000), caps=0x1000, caps2=0, payload=b""):
    header = struct.pack("<7I", 124, 0x1007 | flags, height, width, 0, depth, mips)
    header += b"\0" * 44
    header += struct.pack("<8I", 32, pf_flags, fourcc, bits, *masks)
    header += struct.pack("<5I", caps, caps2, 0, 0, 0)
    return b"DDS " + header + payload


def fourcc(code):
    return struct.unpack("<I", code.encode())[0]


write("d3dx_image", "argb_mips.dds", dds(4, 4, flags=0x20000, mips=3, caps=0x401008,
                                         payload=bytes(range(64)) + bytes(16) + bytes(4)))
write("d3dx_image", "dxt1_mips.dds", dds(8, 8, flags=0x20000, mips=4, pf_flags=0x4, fourcc=fourcc("DXT1"),
                                         bits=0, masks=(0, 0, 0, 0), caps=0x401008,
                                         payload=b"\x5a" * (32 + 8 + 8 + 8)))
write("d3dx_image", "dxt5.dds", dds(4, 4, pf_flags=0x4, fourcc=fourcc("DXT5"), bits=0, masks=(0, 0, 0, 0),
                                    payload=bytes(range(16))))
write("d3dx_image", "cube.dds", dds(2, 2, caps=0x1008, caps2=0x200 | 0xFC00, payload=b"\x33" * (6 * 16)))
write("d3dx_image", "volume.dds", dds(2, 2, flags=0x800000, depth=2, caps=0x1008, caps2=0x200000,
                                      payload=b"\x77" * 32))
write("d3dx_image", "half.dds", dds(2, 2, pf_flags=0x4, fourcc=113, bits=0, masks=(0, 0, 0, 0),
                                    payload=b"\x11" * 32))
write("d3dx_image", "r5g6b5.dds", dds(4, 4, pf_flags=0x40, bits=16, masks=(0xF800, 0x07E0, 0x001F, 0),
                                      payload=bytes(range(32))))

# Vertex declaration inputs: one plausible declaration (position float3 at
# 0, color at 12, texcoord float2 at 16 on stream 0), floats in the buffers,
# a 20-byte stride, then draws; and a few random ones.
decl = bytes([3,
              0, 0, 0, D3DDECLTYPE_FLOAT3 := 2, 0, 0, 0,
              0, 0, 3, 4, 0, 10, 0,
              0, 0, 4, 1, 0, 5, 0])
rng = random.Random(10)
body = bytes(rng.randrange(256) for _ in range(1400))
write("vertex_declaration_draw", "position_color_uv", decl + struct.pack("<I", 0) + body)
for i in range(4):
    write("vertex_declaration_draw", f"random{i}", bytes(rng.randrange(256) for _ in range(600 + 400 * i)))


# Shader assembly (d3dx_assemble_shader): the listings of the samples and of
# the assembler tests (which hold the seed's listings), as text files. A
# listing is a run of adjacent C string literals whose text starts with a
# version instruction (after comments).
import re

root = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..")
literal_run = re.compile(r'(?:"(?:[^"\\\n]|\\.)*"\s*(?://[^\n]*\n\s*)*)+')
version = re.compile(r'^(?:\s|//[^\n]*\n|;[^\n]*\n)*[vp]s[._]\d[._][\dx]', re.S)


def listings(path):
    text = open(os.path.join(root, path)).read()
    for run in literal_run.finditer(text):
        pieces = re.findall(r'"((?:[^"\\\n]|\\.)*)"', run.group(0))
        listing = "".join(pieces).encode().decode("unicode_escape")
        if version.match(listing) and "\n" in listing:
            yield listing


asm_sources = ["samples/shaders/shaders.cpp", "samples/pixel_shaders/pixel_shaders.cpp",
               "samples/recipes/recipes.cpp", "samples/scene/scene.cpp",
               "tests/unit/shader_asm_test_shaders.h"]
for path in asm_sources:
    stem = os.path.splitext(os.path.basename(path))[0]
    for i, listing in enumerate(listings(path)):
        write("d3dx_assemble_shader", f"{stem}_{i:02d}.asm", listing.encode())


# State sequences (state_sequence_fuzzer.cpp's decoding): a byte opcode
# (modulo 24) and its arguments; Small(v) is a byte that is not 0 modulo 8
# (a plausible value follows) and v; F(x) the same for a float x/32.
def small(v):
    return bytes([1, v & 0xFF])


def f(x):
    return bytes([1, int(x * 32) + 128])


def u32(v):
    return struct.pack("<I", v & 0xFFFFFFFF)


def render_state(state, value):
    return bytes([0, 1, state, 1, value])


def stream(index, stride):
    return bytes([12]) + small(index) + bytes([0, 1]) + small(0) + small(stride)


def draw_primitive(ptype, start, count):
    return bytes([19, ptype, 0]) + small(start) + small(count)


def draw_indexed(ptype, base, min_index, vertices, start, count):
    return bytes([19, ptype, 1]) + small(base + 4) + small(min_index) + small(vertices) + small(start) + small(count)


def clear(flags, color):
    rect = small(2) + small(2) + small(10) + small(10)
    return bytes([18]) + rect * 3 + bytes([1, 1, flags, 1]) + u32(color) + f(1.0) + u32(0)


def state_block(slot, call, block_type=None):
    return bytes([21, slot, call]) + (bytes([1, block_type]) if block_type is not None else b"")


def shader(which, pick):
    return bytes([13]) + small(0) + small(4) + f(0.5) * 8 + bytes([which, pick])


DECLARATION, INDICES16 = bytes([11, 0, 0]), bytes([12]) + small(0) + bytes([2, 0])
begin, end = bytes([16]), bytes([17])
write("state_sequence", "scene_draws", DECLARATION + stream(0, 16) + INDICES16 + clear(7, 0xff336699) + begin
      + draw_primitive(4, 0, 2) + draw_indexed(4, 0, 0, 16, 0, 4) + bytes([19, 4, 2]) + small(16) + small(4) + end)
write("state_sequence", "state_block_record", state_block(0, 0) + render_state(27, 1) + render_state(7, 0)
      + render_state(22, 3) + state_block(0, 1) + state_block(0, 4) + state_block(1, 2, 1) + render_state(8, 2)
      + state_block(1, 4) + state_block(0, 3) + state_block(0, 5))
write("state_sequence", "shaders", DECLARATION + stream(0, 16) + shader(0, 0) + shader(1, 0) + shader(2, 0)
      + shader(3, 0) + begin + draw_primitive(4, 0, 2) + end)
write("state_sequence", "render_target", bytes([15, 1, 1, 1, 0]) + clear(1, 0xffffffff)
      + bytes([15, 4, 0]) + begin + bytes([19, 4, 2]) + small(16) + small(2) + end + bytes([15, 0, 1, 1, 0]))
for i in range(4):
    write("state_sequence", f"random{i}", bytes(rng.randrange(256) for _ in range(200 + 300 * i)))
