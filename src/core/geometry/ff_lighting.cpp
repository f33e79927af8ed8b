// Fixed-function per-vertex lighting: spec partC Y.3 with the errata of
// partC Z applied. Where the seed, the spec and Microsoft's documentation
// differ, the comment at the decision says which one is followed.
#include "core/geometry/ff_lighting.h"

#include <algorithm>
#include <cmath>

#if defined(__SSE2__)
#include <xmmintrin.h>
#endif

namespace soft9 {

namespace {

Vec4 ToVec4(const D3DCOLORVALUE& c) { return {c.r, c.g, c.b, c.a}; }


// Clamps to [0, 1]. NaN becomes 0 (the comparisons are false for NaN): an
// infinite attenuation (all three Attenuation* zero) multiplied by a zero
// color gives NaN, and it must not reach the rasterizer (spec partC C.35,
// [INTERPRET] on a zero denominator: +inf saturates to 1, NaN to 0).
#if defined(__SSE2__)
// MAXPS(v, 0) is v > 0 ? v : 0 and MINPS(t, 1) is t < 1 ? t : 1, lane by
// lane: the scalar Saturate's two selects (NaN -> 0, -0 -> +0), without
// its branches.
Vec4 Saturate(Vec4 c) {
    const __m128 clamped = _mm_min_ps(_mm_max_ps(_mm_loadu_ps(&c.x), _mm_setzero_ps()), _mm_set1_ps(1.0f));
    Vec4 out;
    _mm_storeu_ps(&out.x, clamped);
    return out;
}
#else
float Saturate(float v) { return v > 0.0f ? (v < 1.0f ? v : 1.0f) : 0.0f; }
Vec4 Saturate(Vec4 c) { return {Saturate(c.x), Saturate(c.y), Saturate(c.z), Saturate(c.w)}; }
#endif

// The per-light sums and the final color arithmetic, four channels at once:
// in SSE2 each lane's product and sum is the scalar one (MULPS / ADDPS are
// IEEE single-precision operations lane by lane), so the colors are the
// scalar form's bit for bit; g++ -O2 otherwise keeps the Vec4s scalar and
// moves them through memory.
#if defined(__SSE2__)
using Color = __m128;
Color LoadColor(const Vec4& c) { return _mm_loadu_ps(&c.x); }
Color ZeroColor() { return _mm_setzero_ps(); }
Color AddColors(Color a, Color b) { return _mm_add_ps(a, b); }
Color ModulateColors(Color a, Color b) { return _mm_mul_ps(a, b); }
// sum + c * s, each channel.
Color AddScaled(Color sum, const Vec4& c, float s) { return _mm_add_ps(sum, _mm_mul_ps(LoadColor(c), _mm_set1_ps(s))); }
// (c.x, c.y, c.z, w).
Vec4 StoreRgb(Color c, float w) {
    Vec4 out;
    _mm_storeu_ps(&out.x, c);
    out.w = w;
    return out;
}
#else
// Component-wise product of two colors.
Vec4 Modulate(Vec4 a, Vec4 b) { return {a.x * b.x, a.y * b.y, a.z * b.z, a.w * b.w}; }
using Color = Vec4;
Color LoadColor(const Vec4& c) { return c; }
Color ZeroColor() { return Vec4{}; }
Color AddColors(Color a, Color b) { return a + b; }
Color ModulateColors(Color a, Color b) { return Modulate(a, b); }
Color AddScaled(Color sum, const Vec4& c, float s) { return sum + c * s; }
Vec4 StoreRgb(Color c, float w) { return {c.x, c.y, c.z, w}; }
#endif

// The color a *MATERIALSOURCE state selects (spec partC R-C.25, C.30.3,
// C.31.3, C.32.3, C.33.2): the vertex's first or second color when the
// state names it and the vertex has it, otherwise the matching material
// color (the seed's "material ambient" fallback at L4534/L4622 is erratum
// Z.19). COLORVERTEX FALSE makes every state behave as D3DMCS_MATERIAL
// (spec R-C.25.4). Values other than COLOR1/COLOR2 select the material.
Vec4 SourceColor(DWORD source, const LightingSetup& setup, const LightingInput& input,
                 const D3DCOLORVALUE& materialColor) {
    if (setup.colorVertex) {
        if (source == D3DMCS_COLOR1 && input.hasDiffuse) return input.diffuse;
        if (source == D3DMCS_COLOR2 && input.hasSpecular) return input.specular;
    }
    return ToVec4(materialColor);
}

// The spotlight factor of spec partC C.35 (seed L4881). `rho` is the cosine
// between the spot axis and the light-to-vertex direction. Testing the inner
// cone first means the power is only reached with
// cosHalfPhi < rho <= cosHalfTheta, so its denominator is strictly positive:
// Theta == Phi (a hard-edged cone) never divides by zero, and an invalid
// Theta > Phi lights the inner cone fully and nothing else. Falloff is used
// as given: 0 gives pow(x, 0) = 1 (a hard edge at Phi/2), a negative value
// exceeds 1 in the penumbra (spec Z.14: the formula, not the "0..1" prose).
float SpotFactor(const CameraSpaceLight& light, float rho) {
    if (rho > light.cosHalfTheta) return 1.0f;
    if (rho <= light.cosHalfPhi) return 0.0f;
    const float t = (rho - light.cosHalfPhi) / (light.cosHalfTheta - light.cosHalfPhi);
    return std::pow(t, light.falloff);
}

}  // namespace

CameraSpaceLight ToCameraSpace(const D3DLIGHT9& light, const D3DMATRIX& view) {
    CameraSpaceLight out;
    out.type = light.Type;
    out.diffuse = ToVec4(light.Diffuse);
    out.specular = ToVec4(light.Specular);
    out.ambient = ToVec4(light.Ambient);
    // Lights are in world space, so only the view matrix moves them (spec
    // partC R-C.34.5/R-C.34.6; the seed's wvMatrix at L4819 is erratum Z.24).
    out.position = Xyz(TransformPoint({light.Position.x, light.Position.y, light.Position.z}, view));
    out.direction = Normalize(TransformDirection({light.Direction.x, light.Direction.y, light.Direction.z}, view));
    out.range = light.Range;
    out.attenuation0 = light.Attenuation0;
    out.attenuation1 = light.Attenuation1;
    out.attenuation2 = light.Attenuation2;
    out.falloff = light.Falloff;
    // Theta and Phi are full cone angles; D3D9 halves them (R-C.23.4).
    out.cosHalfTheta = std::cos(light.Theta * 0.5f);
    out.cosHalfPhi = std::cos(light.Phi * 0.5f);
    return out;
}

LitColors LightVertex(const LightingSetup& setup, const LightingInput& input) {
    const D3DMATERIAL9& material = setup.material;
    const Vec4 ca = SourceColor(setup.ambientSource, setup, input, material.Ambient);
    const Vec4 cd = SourceColor(setup.diffuseSource, setup, input, material.Diffuse);
    const Vec4 cs = SourceColor(setup.specularSource, setup, input, material.Specular);
    const Vec4 ce = SourceColor(setup.emissiveSource, setup, input, material.Emissive);

    // Per-light sums, clamped only once at the end so that negative ("dark")
    // lights subtract (spec R-C.19.5, R-C.31.6). Light alpha is not used
    // (R-C.24.5), so the sums are RGB; their alpha stays 0.
    Color ambientSum = ZeroColor();
    Color diffuseSum = ZeroColor();
    Color specularSum = ZeroColor();
    Vec3 toEye{};  // worked out for the first light with a highlight, the same for all
    bool toEyeKnown = false;
    for (const CameraSpaceLight& light : setup.lights) {
        Vec3 toLight;  // L: normalized, from the vertex to the light
        float attenuation = 1.0f;  // directional lights: 1 (R-C.35.1)
        float spot = 1.0f;
        if (light.type == D3DLIGHT_DIRECTIONAL) {
            // The light travels along `direction`; the vertex-to-light
            // vector is its negation (R-C.34.6).
            toLight = -light.direction;
        } else {
            const Vec3 offset = light.position - input.position;  // norm(Lp - V), erratum Z.24
            const float distance = Length(offset);
            // Beyond Range the light adds nothing at all, its ambient
            // included (R-C.35.2/R-C.35.5). d == Range is still lit.
            if (distance > light.range) continue;
            toLight = distance > 0.0f ? offset * (1.0f / distance) : offset;
            // 1 / (a0 + a1 d + a2 d^2); a zero denominator gives +inf, which
            // saturates (see Saturate).
            attenuation = 1.0f / (light.attenuation0 + light.attenuation1 * distance +
                                  light.attenuation2 * distance * distance);
            if (light.type == D3DLIGHT_SPOT) {
                // rho = norm(Ldcs) . norm(Ldir), Ldcs the negated spot
                // direction (seed L4900; the "vertex to light" prose at
                // L4165 has the sign wrong, erratum Z.12).
                spot = SpotFactor(light, Dot(-light.direction, toLight));
                if (spot == 0.0f) continue;  // outside the outer cone: nothing
            }
        }
        const float scale = attenuation * spot;
        ambientSum = AddScaled(ambientSum, light.ambient, scale);

        // Without a normal the dot-product terms are zero and only ambient
        // and emissive remain (DirectX 8 SDK, "Basic Lighting Formula").
        if (!input.hasNormal) continue;
        // N.L is clamped at 0 per light (DirectX 8 SDK "Lighting Notation":
        // the dot product in these formulas is max(a.b, 0); spec Z.22).
        // Skipping the light keeps 0 * inf out of the sums.
        const float nDotL = Dot(input.normal, toLight);
        if (!(nDotL > 0.0f)) continue;
        diffuseSum = AddScaled(diffuseSum, light.diffuse, nDotL * scale);

        // Specular only with SPECULARENABLE and, like Windows, only from a
        // light in front of the surface (N.L > 0, spec R-C.32 [INTERPRET]).
        if (!setup.specularEnable) continue;
        // The vertex-to-eye direction: camera space has the eye at the
        // origin, so norm(-V) for a local viewer. For a non-local viewer
        // D3D9 uses (0, 0, -1): the camera looks down +z, so the eye is
        // toward -z (DirectX 8 SDK "Specular Formula":
        // h = norm((0,0,-1) + Ld)). The seed's (0, 0, 1) at L4650 is
        // erratum Z.23 and is not followed.
        if (!toEyeKnown) {
            toEye = setup.localViewer ? Normalize(-input.position) : Vec3{0.0f, 0.0f, -1.0f};
            toEyeKnown = true;
        }
        const Vec3 halfway = Normalize(toLight + toEye);
        // max(N.H, 0)^Power, the same clamped dot product. Power is used as
        // given: Power 0 gives pow(x, 0) = 1 (also at N.H <= 0, C's
        // pow(0, 0)), so a zero power is a full-strength highlight over the
        // lit side (spec C.37: matte needs Power 0 *and* black Specular); a
        // negative power exceeds 1 and saturates at the final clamp.
        const float nDotH = std::max(Dot(input.normal, halfway), 0.0f);
        specularSum = AddScaled(specularSum, light.specular, std::pow(nDotH, material.Power) * scale);
    }

    // D3DRS_AMBIENT's alpha is ignored (spec Z.11).
    const Vec4 globalAmbient{setup.globalAmbient.x, setup.globalAmbient.y, setup.globalAmbient.z, 0.0f};
    const Color ambient = ModulateColors(LoadColor(ca), AddColors(LoadColor(globalAmbient), ambientSum));
    const Color diffuse = ModulateColors(LoadColor(cd), diffuseSum);

    LitColors out;
    // Ambient + diffuse + emissive go to the output diffuse (R-C.29.9); its
    // alpha is the diffuse source's alpha, clamped (R-C.25.2; DirectX 6 SDK
    // "Diffuse Reflection Model": the vertex diffuse alpha if present, else
    // the material diffuse alpha clamped to [0, 255]).
    out.diffuse = Saturate(StoreRgb(AddColors(AddColors(ambient, diffuse), LoadColor(ce)), cd.w));

    // The specular alpha is not a lighting result: "the alpha component is
    // not used in the lighting equations" (DirectX 8 SDK, "Basic Lighting
    // Formula"), and the fog value always comes from the specular alpha
    // (R-C.25.3). So the vertex's own specular alpha (0 when it has none,
    // the D3D9 default) is carried through, lit or not, as Wine's draw path
    // does (a Wine 8 probe: the fog of a lit vertex follows its
    // vertex specular alpha, SPECULARENABLE on or off). The
    // spec's note (Y.3) that Windows accumulates a per-light specular alpha
    // has no Microsoft source and is not followed. The vertex-fog stage
    // replaces this alpha when a fog mode is active.
    const float specularAlpha = input.hasSpecular ? input.specular.w : 0.0f;
    if (setup.specularEnable) {
        out.specular = Saturate(StoreRgb(ModulateColors(LoadColor(cs), specularSum), specularAlpha));
    } else {
        // SPECULARENABLE FALSE computes no highlight. Windows then passes
        // the vertex's specular color through (tested on Windows by the
        // DXVK developers, dxvk PR #5296), which is black (0, 0, 0, 0) for a
        // vertex without one, the value the DirectX 8 SDK documents.
        out.specular = input.hasSpecular ? Saturate(input.specular) : Vec4{0.0f, 0.0f, 0.0f, 0.0f};
    }
    return out;
}

LitColors UnlitVertexColors(const LightingInput& input) {
    // With lighting off the vertex colors pass through, scaled and clamped;
    // a missing diffuse is white (255, 255, 255, 255) and a missing specular
    // black (0, 0, 0, 0) (DirectX 8 SDK, "Basic Lighting Formula", Lighting
    // Off; COLORVERTEX is ignored).
    LitColors out;
    out.diffuse = input.hasDiffuse ? Saturate(input.diffuse) : Vec4{1.0f, 1.0f, 1.0f, 1.0f};
    out.specular = input.hasSpecular ? Saturate(input.specular) : Vec4{0.0f, 0.0f, 0.0f, 0.0f};
    return out;
}

}  // namespace soft9
