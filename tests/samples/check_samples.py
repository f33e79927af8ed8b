#!/usr/bin/env python3
"""Runs every sample program headless into a PNG (as scripts/main.sh does) and
checks key pixels against values computed here from what each sample draws:
the Clear rectangles of `clear`, the Gouraud centroid of `vertices`, the
background and the lit cylinder of `lighting`, the Gouraud formula of the
programming guide (R = (1 - x) / 2, G = |x - y| / 2, B = (y + 1) / 2 in the
quad's own coordinates) and the lit quad of `shaders`.
Usage: check_samples.py <directory with sample_* programs> <work directory>"""
import os
import struct
import subprocess
import sys
import zlib


def read_png(path):
    """8-bit RGB/RGBA, non-interlaced PNG -> (width, height, pixel(x, y))."""
    data = open(path, "rb").read()
    assert data[:8] == b"\x89PNG\r\n\x1a\n", path
    i, idat, width, height, color_type = 8, b"", 0, 0, 0
    while i < len(data):
        (length,) = struct.unpack(">I", data[i:i + 4])
        kind, body = data[i + 4:i + 8], data[i + 8:i + 8 + length]
        i += 12 + length
        if kind == b"IHDR":
            width, height, depth, color_type = struct.unpack(">IIBB", body[:10])
            assert depth == 8 and color_type in (2, 6), (path, depth, color_type)
        elif kind == b"IDAT":
            idat += body
    raw = zlib.decompress(idat)
    bpp = 4 if color_type == 6 else 3
    stride = width * bpp
    rows, previous, k = [], bytearray(stride), 0
    for _ in range(height):
        kind, line = raw[k], bytearray(raw[k + 1:k + 1 + stride])
        k += 1 + stride
        for x in range(stride):
            a = line[x - bpp] if x >= bpp else 0
            b = previous[x]
            c = previous[x - bpp] if x >= bpp else 0
            if kind == 1:
                line[x] = (line[x] + a) & 255
            elif kind == 2:
                line[x] = (line[x] + b) & 255
            elif kind == 3:
                line[x] = (line[x] + (a + b) // 2) & 255
            elif kind == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                line[x] = (line[x] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        rows.append(line)
        previous = line
    return width, height, lambda x, y: tuple(rows[y][x * bpp:x * bpp + 3])


failures = []


def expect_pixel(name, pixel, x, y, expected, tolerance=0):
    got = pixel(x, y)
    if any(abs(g - e) > tolerance for g, e in zip(got, expected)):
        failures.append(f"{name} ({x}, {y}): {got}, expected {expected} +-{tolerance}")


def expect_not(name, pixel, x, y, background):
    if pixel(x, y) == background:
        failures.append(f"{name} ({x}, {y}): still the background {background}")


def byte(v):
    return round(min(1.0, max(0.0, v)) * 255)


def check_clear(pixel):
    background = (32, 48, 96)
    expect_pixel("clear", pixel, 2, 2, background)
    bars = [(255, 255, 255), (255, 255, 0), (0, 255, 255), (0, 255, 0), (255, 0, 255), (255, 0, 0), (0, 0, 255),
            (0, 0, 0)]
    for i, color in enumerate(bars):
        expect_pixel("clear", pixel, i * 80 + 40, 100, color)
        expect_pixel("clear", pixel, i * 80 + 4, 100, background)  # the 8-pixel gap between bars
    for y0 in range(272, 480 - 16 - 32 + 1, 32):
        for x0 in range(32, 640 - 32 - 32 + 1, 32):
            orange = ((x0 // 32) + (y0 // 32)) % 2 == 0
            expect_pixel("clear", pixel, x0 + 16, y0 + 16, (240, 160, 32) if orange else background)


def check_vertices(pixel):
    expect_pixel("vertices", pixel, 2, 2, (0, 0, 255))
    # The centroid of (320, 50) red, (570, 430) green, (70, 430) cyan is
    # (320, 303.3): each vertex weighs about a third.
    expect_pixel("vertices", pixel, 320, 303, (85, 170, 85), 3)


def check_lighting(pixel):
    expect_pixel("lighting", pixel, 2, 2, (0, 0, 64))
    expect_not("lighting", pixel, 320, 240, (0, 0, 64))


def check_shaders(pixel):
    background = (16, 16, 40)
    expect_pixel("shaders", pixel, 2, 2, background)
    # Left quad: local (lx, ly) = ((x_ndc + 0.5) / 0.45, y_ndc / 0.9) on a 640x320 target.
    for px, py in ((160, 160), (60, 60), (250, 280), (100, 200)):
        x_ndc, y_ndc = px / 320.0 - 1.0, 1.0 - py / 160.0
        lx, ly = (x_ndc + 0.5) / 0.45, y_ndc / 0.9
        expected = (byte((1 - lx) / 2), byte(abs(lx - ly) / 2), byte((ly + 1) / 2))
        expect_pixel("shaders", pixel, px, py, expected, 3)
    expect_not("shaders", pixel, 480, 160, background)


def check_matrices(pixel):
    """The last frame: the triangle turned by 7 pi / 28 about y, through
    D3DXMatrixLookAtLH(eye (0, 3, -5), at 0, up y) and
    D3DXMatrixPerspectiveFovLH(pi / 4, 640 / 480, 1, 100), computed here from
    the D3DX reference formulas; the colour at the screen centroid is the
    perspective-correct blend of the vertex colours."""
    import math
    angle = 7 * math.pi / 28
    c, s = math.cos(angle), math.sin(angle)
    eye = (0.0, 3.0, -5.0)

    def norm(v):
        n = math.sqrt(sum(x * x for x in v))
        return tuple(x / n for x in v)

    def cross(a, b):
        return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])

    def dot(a, b):
        return sum(x * y for x, y in zip(a, b))

    zaxis = norm(tuple(-e for e in eye))
    xaxis = norm(cross((0.0, 1.0, 0.0), zaxis))
    yaxis = cross(zaxis, xaxis)
    y_scale = 1 / math.tan(math.pi / 8)
    x_scale = y_scale / (640 / 480)
    q = 100 / 99
    screen = []
    for x, y, z in ((-1, -1, 0), (1, -1, 0), (0, 1, 0)):
        wx, wy, wz = x * c + z * s, y, -x * s + z * c  # D3DXMatrixRotationY, row vectors
        d = (wx - eye[0], wy - eye[1], wz - eye[2])
        vx, vy, vz = dot(d, xaxis), dot(d, yaxis), dot(d, zaxis)
        cx, cy, cw = vx * x_scale, vy * y_scale, vz  # w = view z
        screen.append(((cx / cw + 1) * 320, (1 - cy / cw) * 240, cw))
    colors = [(1, 0, 0), (0, 0, 1), (1, 1, 1)]
    px = round(sum(p[0] for p in screen) / 3)
    py = round(sum(p[1] for p in screen) / 3)
    (x0, y0, w0), (x1, y1, w1), (x2, y2, w2) = screen
    area = (x1 - x0) * (y2 - y0) - (x2 - x0) * (y1 - y0)
    l1 = ((px - x0) * (y2 - y0) - (x2 - x0) * (py - y0)) / area
    l2 = ((x1 - x0) * (py - y0) - (px - x0) * (y1 - y0)) / area
    l0 = 1 - l1 - l2
    weights = [l0 / w0, l1 / w1, l2 / w2]
    total = sum(weights)
    color = tuple(byte(sum(w * col[k] for w, col in zip(weights, colors)) / total) for k in range(3))
    expect_pixel("matrices", pixel, 2, 2, (0, 0, 0))
    expect_pixel("matrices", pixel, px, py, color, 3)


def check_textures(pixel):
    """The camera-space texgen maps the view centre to texture (0.5, 0.5),
    the centre of the rings image: its inner ring colour (250, 200, 40)
    times a grey diffuse between 0.5 and 1 (bottom white, top 0x80)."""
    expect_pixel("textures", pixel, 2, 2, (0, 0, 255))
    r, g, b = pixel(320, 240)
    for k, full in enumerate((250, 200, 40)):
        value = (r, g, b)[k]
        if not (full * 0.5 - 3 <= value <= full + 3):
            failures.append(f"textures (320, 240): {(r, g, b)} is not (250, 200, 40) times a grey in [0.5, 1]")
            break


checks = {"clear": check_clear, "matrices": check_matrices, "textures": check_textures, "vertices": check_vertices, "lighting": check_lighting, "shaders": check_shaders}


# --- pixel_shaders, recipes, scene -----------------------------------------
# Expected values come from the D3D9 definitions the samples exercise: the
# fan barycentrics of the guide's quad (spec partE E17), the ps_1_1 mul / lrp
# definitions (E21.2, E21.3), point sampling (texel floor(u * size)), the
# blend equation Src * SrcBlend + Dest * DestBlend (partB2 blend factor
# table), fixed-function lighting ambient * Ma + Ld * Md * N.L (partB2), the
# stage MODULATE product (partD) and linear fog (end - d) / (end - start)
# (partA2 A2.15). The images are 8-bit: tolerances of a few units cover the
# rounding of 8-bit vertex colours, textures and render targets.

def fan_weights(x, y):
    """The guide's quad (-1,-1), (1,-1), (1,1), (-1,1) drawn as the fan
    (0,1,2), (0,2,3): the barycentric weight of each corner at (x, y)."""
    if y <= x:
        return ((1 - x) / 2, (x - y) / 2, (y + 1) / 2, 0.0)
    return ((1 - y) / 2, 0.0, (x + 1) / 2, (y - x) / 2)


def fan_color(x, y, corners):
    w = fan_weights(x, y)
    return tuple(sum(w[i] * corners[i][k] for i in range(4)) for k in range(3))


def unit(rgb8):
    return tuple(c / 255 for c in rgb8)


def expand565(r5, g6, b5):
    return (r5 / 31, g6 / 63, b5 / 31)


def logo_texel(tx, ty):
    """pixel_shaders' stand-in for DX5_Logo.bmp (MakeLogoTexture)."""
    if (tx - 32) ** 2 + (ty - 32) ** 2 < 144:
        return expand565(31, 63, 0)
    if ty < 32:
        return expand565(0, 63, 0) if tx >= 32 else expand565(31, 0, 0)
    return expand565(31, 63, 31) if tx >= 32 else expand565(0, 0, 31)


def snow_texel(tx, ty):
    """pixel_shaders' stand-in for snow2.jpg (MakeSnowTexture)."""
    return expand565(31, 63, 31) if (tx * 73 + ty * 151) % 64 < 5 else expand565(12, 40, 26)


def check_pixel_shaders(pixel):
    """Four 256x256 viewports; in each, pixel (px, py) samples NDC
    (px / 128 - 1, 1 - py / 128) (D3D9 pixel centres are at integer
    coordinates). Texture coordinates u = px / 256 put pixel px at texel
    px / 4: the pixels chosen (px = 2 mod 4) sit half a texel from any texel
    edge, so point sampling picks one texel for sure. The R5G6B5 textures
    expand to 8 bits by v / 31 (or bit replication, at most 1 apart): with
    the vertex-colour interpolation, +-3."""
    red, green, blue, white = (1, 0, 0), (0, 1, 0), (0, 0, 1), (1, 1, 1)
    yellow = (1, 1, 0)
    gouraud = (red, green, blue, white)  # E17 and E21.2 corners
    mixer = (blue, red, yellow, white)  # E21.3 corners (intended colours)
    for py in range(6, 256, 20):
        for px in range(6, 256, 20):
            x, y = px / 128 - 1, 1 - py / 128
            tx, ty = px // 4, py // 4          # E21.1 / E21.2: u = (x + 1) / 2, v = (1 - y) / 2
            mirrored = 63 - px // 4            # E21.3: u = (1 - x) / 2 = 1 - px / 256
            v0 = fan_color(x, y, gouraud)
            logo = logo_texel(tx, ty)
            expected = [
                v0,                                                      # mov r0, v0
                logo,                                                    # tex t0 / mov r0, t0
                tuple(a * b for a, b in zip(v0, logo)),                  # mul r0, v0, t0
                tuple(c * t0 + (1 - c) * t1 for c, t0, t1 in             # lrp r0, v0, t0, r1
                      zip(fan_color(x, y, mixer), logo_texel(mirrored, ty), snow_texel(mirrored, ty))),
            ]
            for i, color in enumerate(expected):
                expect_pixel(f"pixel_shaders panel {i + 1}", pixel, i * 256 + px, py,
                             tuple(byte(c) for c in color), 3)


def blend(src, src_alpha, dst, src_factor, dst_factor):
    """Final = Src * SrcBlend + Dest * DestBlend (D3DBLENDOP_ADD), clamped;
    the factors of the partB2 table, for an X8R8G8B8 target."""
    def factor(name):
        return {"ZERO": (0, 0, 0), "ONE": (1, 1, 1), "SRCALPHA": (src_alpha,) * 3,
                "INVSRCALPHA": (1 - src_alpha,) * 3, "SRCCOLOR": src,
                "INVSRCCOLOR": tuple(1 - c for c in src), "DESTCOLOR": dst}[name]
    fs, fd = factor(src_factor), factor(dst_factor)
    return tuple(byte(s * a + d * b) for s, a, d, b in zip(src, fs, dst, fd))


def check_recipes(pixel):
    """Eight 200x200 panels under 24-pixel label strips (800x448)."""
    black = (0, 0, 0)
    corners = ((1, 0, 0), (0, 1, 0), (0, 0, 1), (1, 1, 1))
    # Top row, panels 1-3: the quad spans NDC -0.8..0.8 of a 200x200
    # viewport at (200 * column, 24); local pixel (lx, ly) is quad
    # coordinate q = (lx / 100 - 1) / 0.8. Texture set 0 is (q + 1) / 2, set
    # 1 twice that (wrapping); 64-texel textures, 8-texel cells: the chosen
    # lx = 10 (mod 20) and ly = 5 (mod 10) are at least a texel from any
    # cell edge of either set.
    for ly in range(25, 180, 10):
        for lx in range(30, 180, 20):
            qx, qy = (lx / 100 - 1) / 0.8, (1 - ly / 100) / 0.8
            u, v = (qx + 1) / 2, (1 - qy) / 2
            t0x, t0y = int(u * 64), int(v * 64)
            checker = 128 / 255 if (t0x // 8 + t0y // 8) % 2 else 1.0
            stripe = 0.0 if (int(2 * v * 64) % 64 // 8) % 2 else 1.0
            diffuse = fan_color(qx, qy, corners)
            specular = 32 / 255
            streams = tuple(byte(d * checker + specular * stripe) for d in diffuse)  # mul, then mad
            for column in (0, 1):  # one interleaved stream and three streams: the same image
                expect_pixel(f"recipes {column + 1} stream(s)", pixel, column * 200 + lx, 24 + ly, streams, 3)
            expect_pixel("recipes indexed", pixel, 400 + lx, 24 + ly, tuple(byte(c) for c in diffuse), 3)
            if pixel(lx, 24 + ly) != pixel(200 + lx, 24 + ly):
                failures.append(f"recipes ({lx}, {24 + ly}): 1 stream {pixel(lx, 24 + ly)} != "
                                f"3 streams {pixel(200 + lx, 24 + ly)}")
    expect_pixel("recipes streams background", pixel, 5, 30, black)
    # Panel 4: four instances of a quad of half size 0.3 at offsets +-0.45,
    # each filled with its instance colour.
    for dx, dy, color in ((-0.45, -0.45, (0xe0, 0x40, 0x40)), (0.45, -0.45, (0x40, 0xc0, 0x40)),
                          (-0.45, 0.45, (0x40, 0x60, 0xe0)), (0.45, 0.45, (0xe0, 0xc0, 0x40))):
        cx, cy = round((dx + 1) * 100), round((1 - dy) * 100)
        for ox, oy in ((0, 0), (-20, -20), (20, 20), (-20, 20)):
            expect_pixel("recipes instanced", pixel, 600 + cx + ox, 24 + cy + oy, color)
    expect_pixel("recipes instanced gap", pixel, 700, 124, black)
    # Bottom row: destination [10, 130) x [10, 190), source [70, 190) x
    # [40, 160) in panel coordinates (panel top at y = 248).
    recipes = (
        ("SRCALPHA", "INVSRCALPHA", (255, 0, 0), 64, (0, 0, 255)),
        ("ONE", "ONE", (64, 128, 192), 255, (128, 128, 128)),
        ("DESTCOLOR", "ZERO", (128, 128, 128), 255, (128, 255, 0)),
        ("SRCCOLOR", "INVSRCCOLOR", (128, 64, 255), 255, (255, 255, 0)),
    )
    for column, (sf, df, src, alpha, dst) in enumerate(recipes):
        x0, y0 = column * 200, 248
        name = f"recipes {sf}/{df}"
        s, d, a = unit(src), unit(dst), alpha / 255
        for ly in (20, 100, 180):
            expect_pixel(name + " destination", pixel, x0 + 40, y0 + ly, dst)
        for lx, ly in ((80, 50), (100, 100), (125, 150)):
            expect_pixel(name + " over destination", pixel, x0 + lx, y0 + ly, blend(s, a, d, sf, df), 1)
        for lx, ly in ((140, 50), (160, 100), (185, 150)):
            expect_pixel(name + " over black", pixel, x0 + lx, y0 + ly, blend(s, a, (0, 0, 0), sf, df), 1)
        expect_pixel(name + " background", pixel, x0 + 160, y0 + 20, black)
    # Every label strip holds some label pixels (the label colour).
    for row_top in (0, 224):
        for column in range(4):
            lit = sum(pixel(x, y) == (230, 230, 230)
                      for x in range(column * 200, column * 200 + 200, 2) for y in range(row_top + 7, row_top + 17))
            if lit == 0:
                failures.append(f"recipes label strip ({column}, {row_top}) is empty")


def check_scene(pixel):
    """The last of 8 frames. Ground pixels where everything is flat are
    recomputed from the scene's constants (samples/scene/scene.cpp): the
    ray through the pixel meets the ground y = 0 at eye depth z, which gives
    the fog factor (table fog from eye depth: W-friendly projection), the
    stone and light-map texels and, the ground's normal being +y, the lit
    colour ambient * Ma + sun * Md * N.L. The point light must not reach
    any corner of the pixel's grid cell (the fixed function lights per
    vertex). Then the right half (vs_2_0 / ps_2_0) must match the left
    half (fixed function)."""
    import math

    def norm(v):
        n = math.sqrt(sum(c * c for c in v))
        return tuple(c / n for c in v)

    def cross(a, b):
        return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])

    eye, at = (0.0, 4.0, -9.0), (0.0, 0.5, 0.0)
    zaxis = norm(tuple(a - e for a, e in zip(at, eye)))
    xaxis = norm(cross((0.0, 1.0, 0.0), zaxis))
    yaxis = cross(zaxis, xaxis)
    scale = 1 / math.tan(math.pi / 8)  # aspect 1: x and y scale alike
    fog_color, fog_start, fog_end = (150, 170, 200), 2.0, 24.0
    ambient = 40 / 255
    sun = norm((-0.4, -1.0, 0.5))
    n_dot_l = max(0.0, -sun[1])
    lit = tuple(min(1.0, ambient + c * n_dot_l) for c in (0.5, 0.5, 0.45))  # Ma = Md = white
    lamp_angle = 7 * math.pi / 8
    lamp, lamp_range = (2.0 * math.cos(lamp_angle), 2.5, 2.0 * math.sin(lamp_angle)), 4.5
    checked = 0
    expect_pixel("scene sky", pixel, 200, 2, fog_color)
    expect_pixel("scene sky", pixel, 600, 2, fog_color)
    for py in range(200, 400, 3):
        for px in range(2, 400, 3):
            nx, ny = px / 200 - 1, 1 - py / 200
            ray = tuple(nx / scale * xa + ny / scale * ya + za for xa, ya, za in zip(xaxis, yaxis, zaxis))
            if ray[1] >= 0:
                continue
            z = -eye[1] / ray[1]  # eye depth of the ground point
            gx, gz = eye[0] + z * ray[0], eye[2] + z * ray[2]
            # In front of every object (they stand at z > -3.5), on the ground.
            if not (-10 <= gz <= -3.6 and abs(gx) <= 10):
                continue
            # The point light reaches no corner of the grid cell.
            cx, cz = math.floor(gx), math.floor(gz)
            if min(math.dist((lamp[0], lamp[1], lamp[2]), (x, 0, zz))
                   for x in (cx, cx + 1) for zz in (cz, cz + 1)) <= lamp_range + 1e-3:
                continue
            # The light map is flat (150) beyond 10 texels (3.125 units)
            # from the centre, plus a bilinear texel (0.3125 units) of margin.
            if math.hypot(gx, gz) < 3.6:
                continue
            # Stone: u = x / 2, v = -z / 2, 64 texels, 16-texel tiles; the
            # bilinear footprint stays inside one tile.
            su, sv = (gx / 2 * 64) % 64, (-gz / 2 * 64) % 64
            if not (1.5 <= su % 16 <= 14.5 and 1.5 <= sv % 16 <= 14.5):
                continue
            stone = (150, 140, 120) if (int(su) // 16 + int(sv) // 16) % 2 else (210, 200, 180)
            f = min(1.0, max(0.0, (fog_end - z) / (fog_end - fog_start)))
            color = tuple(s / 255 * l * 150 / 255 for s, l in zip(stone, lit))
            expected = tuple(byte(f * c + (1 - f) * g / 255) for c, g in zip(color, fog_color))
            expect_pixel("scene ground (fixed function)", pixel, px, py, expected, 2)
            expect_pixel("scene ground (shaders)", pixel, 400 + px, py, expected, 2)
            checked += 1
    if checked < 20:
        failures.append(f"scene: only {checked} flat ground pixels to check")
    # The shader half reproduces the fixed-function half: on a grid over the
    # whole image, at most 2 % of the points (those on an object's edge,
    # where the two transforms may round a vertex differently) may differ
    # by more than 4.
    differ = total = 0
    for py in range(1, 400, 4):
        for px in range(1, 400, 4):
            total += 1
            if any(abs(a - b) > 4 for a, b in zip(pixel(px, py), pixel(400 + px, py))):
                differ += 1
    if differ > total // 50:
        failures.append(f"scene: {differ} of {total} grid points differ between the two halves")


checks.update({"pixel_shaders": check_pixel_shaders, "recipes": check_recipes, "scene": check_scene})

def teapot_patches():
    """Newell's teapot data as soft9's D3DXCreateTeapot uses it
    (src/x/teapot_patches.h): (patches, points)."""
    import re
    text = open(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "src", "x",
                             "teapot_patches.h")).read()
    start = text.index("kTeapotPatches[kTeapotPatchCount][16] = {")
    patch_text = text[start:text.index("};", start)]
    patches = [[int(i) for i in row.split(",")] for row in re.findall(r"\{([0-9, ]+)\}", patch_text)]
    point_text = text[text.index("kTeapotPoints[kTeapotPointCount][3] = {"):]
    number = r"(-?[0-9.]+)f"
    points = [tuple(float(c) for c in m) for m in re.findall(r"\{" + number + ", " + number + ", " + number + r"\}",
                                                              point_text)]
    assert len(patches) == 32 and len(points) == 306, (len(patches), len(points))
    return patches, points


def check_meshes(pixel):
    """The last frame: D3DXCreateTeapot turned a full turn (identity) about y,
    seen from (0, 0, -5) through D3DXMatrixPerspectiveFovLH(pi / 4, 4 / 3, 1,
    100), lit per vertex by the material (0.8, 0.6, 0.2) (diffuse and ambient),
    D3DRS_AMBIENT grey 32 and a white directional light along (0, -0.5, 1).
    The screen centre sees the body's front at height 0: its colour is a blend
    (Gouraud) of the lit colours of the grid vertices around that point, so it
    lies between their smallest and largest. The teapot lies inside its
    control points' bounding box: pixels outside the box's projection are the
    background."""
    import math
    background = (16, 24, 48)
    patches, points = teapot_patches()

    def bernstein(t, derivative):
        s = 1 - t
        if derivative:
            return [-3 * s * s, 3 * s * s - 6 * t * s, 6 * t * s - 3 * t * t, 3 * t * t]
        return [s ** 3, 3 * t * s * s, 3 * t * t * s, t ** 3]

    def patch_at(p, u, v, du=False, dv=False):
        bu, bv = bernstein(u, du), bernstein(v, dv)
        return [sum(bu[i] * bv[j] * points[patches[p][4 * i + j]][k] for i in range(4) for j in range(4))
                for k in range(3)]

    def to_mesh(q):  # Newell z-up -> the documented y-up placement
        return (q[0] / 2, q[2] / 2 - 0.7875, q[1] / 2)

    def mesh_normal(p, u, v):  # cross(dP/dv, dP/du) points outward
        a, b = patch_at(p, u, v, dv=True), patch_at(p, u, v, du=True)
        n = (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])
        length = math.sqrt(sum(c * c for c in n))
        return (n[0] / length, n[2] / length, n[1] / length)

    material = (0.8, 0.6, 0.2)
    to_light = (0.0, 0.5, -1.0)
    to_light = tuple(c / math.sqrt(1.25) for c in to_light)

    def lit(n):
        diffuse = max(0.0, sum(a * b for a, b in zip(n, to_light)))
        return tuple(byte(m * 32 / 255 + m * diffuse) for m in material)

    # Patch 4 (upper body) runs down from Newell z 2.4 to 0.9 in u; its
    # column v = 1 is the front (-y) meridian, shared with patch 5's v = 0.
    rows = [i / 6 for i in range(7)]
    heights = [to_mesh(patch_at(4, u, 1.0))[1] for u in rows]
    i = next(k for k in range(6) if heights[k] >= 0 >= heights[k + 1])
    corners = [lit(mesh_normal(p, rows[r], v)) for r in (i, i + 1) for p, v in ((4, 5 / 6), (4, 1.0), (5, 1 / 6))]
    low = [min(c[k] for c in corners) - 2 for k in range(3)]
    high = [max(c[k] for c in corners) + 2 for k in range(3)]
    got = pixel(320, 240)
    if not all(lo <= g <= hi for g, lo, hi in zip(got, low, high)):
        failures.append(f"meshes (320, 240): {got}, expected between {low} and {high}")

    y_scale = 1 / math.tan(math.pi / 8)
    x_scale = y_scale / (640 / 480)

    def project(q):
        w = q[2] + 5
        return ((q[0] * x_scale / w + 1) * 320, (1 - q[1] * y_scale / w) * 240)

    mesh_points = [to_mesh(q) for q in points]
    box = [(min(q[k] for q in mesh_points), max(q[k] for q in mesh_points)) for k in range(3)]
    corners2d = [project((x, y, z)) for x in box[0] for y in box[1] for z in box[2]]
    left, right = min(c[0] for c in corners2d), max(c[0] for c in corners2d)
    top, bottom = min(c[1] for c in corners2d), max(c[1] for c in corners2d)
    for x, y in ((2, 2), (637, 477), (left - 3, 240), (right + 3, 240), (320, top - 3), (320, bottom + 3),
                 (left - 3, top - 3), (right + 3, bottom + 3)):
        expect_pixel("meshes", pixel, round(x), round(y), background)
    # The spout to the right, the handle to the left (their front halves).
    for p in (16, 12):
        x, y = project(to_mesh(patch_at(p, 0.5, 0.5)))
        expect_not("meshes", pixel, round(x), round(y), background)


checks["meshes"] = check_meshes

def check_imgui_demo(pixel):
    """Dear ImGui's dark style (StyleColorsDark) at its default layout: the
    demo window (550x680 at (650, 20), focused: it appears last) and the small
    "soft9" window at (20, 20), over the examples' clear color. ImGui turns a
    style color c into the byte int(c * 255 + 0.5)."""
    def style(c):
        return int(c * 255 + 0.5)
    background = (114, 140, 153)
    expect_pixel("imgui_demo", pixel, 5, 5, background)
    expect_pixel("imgui_demo", pixel, 1270, 790, background)
    # Title bars: TitleBgActive (0.16, 0.29, 0.48) and TitleBg (0.04, 0.04, 0.04).
    expect_pixel("imgui_demo", pixel, 1000, 29, (style(0.16), style(0.29), style(0.48)), 1)
    expect_pixel("imgui_demo", pixel, 250, 29, (style(0.04),) * 3, 1)
    # WindowBg (0.06, 0.06, 0.06, 0.94) blended (SRCALPHA, INVSRCALPHA) over the background.
    alpha = style(0.94) / 255
    expect_pixel("imgui_demo", pixel, 900, 500,
                 tuple(round(style(0.06) * alpha + b * (1 - alpha)) for b in background), 2)


checks["imgui_demo"] = check_imgui_demo

programs, work = sys.argv[1], sys.argv[2]
os.makedirs(work, exist_ok=True)
found = sorted(p[len("sample_"):] for p in os.listdir(programs) if p.startswith("sample_"))
for name in found:
    if name not in checks:
        failures.append(f"sample {name} has no pixel check")
        continue
    out = os.path.join(work, name + ".png")
    subprocess.run([os.path.join(programs, "sample_" + name), out], check=True)
    _, _, pixel = read_png(out)
    checks[name](pixel)
for name in checks:
    if name not in found:
        failures.append(f"sample {name} was not built")
for failure in failures:
    print("FAIL:", failure)
print(f"{len(found)} samples checked, {len(failures)} failures")
sys.exit(1 if failures else 0)
