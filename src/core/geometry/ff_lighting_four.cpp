#include "core/geometry/ff_lighting_four.h"

#include <cmath>

#if defined(__SSE2__)
#include <xmmintrin.h>
#endif

namespace soft9 {

namespace {

// The material color LightVertex's SourceColor picks when no vertex color
// can be picked (CanLightFourVertices).
bool PicksVertexColor(DWORD source, const LightingSetup& setup, bool hasDiffuse, bool hasSpecular) {
    if (!setup.colorVertex) return false;
    return (source == D3DMCS_COLOR1 && hasDiffuse) || (source == D3DMCS_COLOR2 && hasSpecular);
}

}  // namespace

bool CanLightFourVertices(const LightingSetup& setup, bool hasNormal, bool hasDiffuse, bool hasSpecular) {
#if defined(__SSE2__)
    if (!hasNormal || hasSpecular) return false;  // a vertex specular alpha rides through: the scalar way
    for (DWORD source : {setup.ambientSource, setup.diffuseSource, setup.specularSource, setup.emissiveSource}) {
        if (PicksVertexColor(source, setup, hasDiffuse, hasSpecular)) return false;
    }
    for (const CameraSpaceLight& light : setup.lights) {
        if (light.type != D3DLIGHT_DIRECTIONAL && light.type != D3DLIGHT_POINT) return false;
    }
    return true;
#else
    (void)setup, (void)hasNormal, (void)hasDiffuse, (void)hasSpecular;
    return false;
#endif
}

#if defined(__SSE2__)
namespace {

// Three channels or coordinates of four vertices, one register each.
struct Lanes3 {
    __m128 x, y, z;
};

__m128 Dot(const Lanes3& a, const Lanes3& b) {
    // (x x + y y) + z z, as Dot(Vec3, Vec3).
    return _mm_add_ps(_mm_add_ps(_mm_mul_ps(a.x, b.x), _mm_mul_ps(a.y, b.y)), _mm_mul_ps(a.z, b.z));
}

__m128 Select(__m128 mask, __m128 ifTrue, __m128 ifFalse) {
    return _mm_or_ps(_mm_and_ps(mask, ifTrue), _mm_andnot_ps(mask, ifFalse));
}

Lanes3 Scale(const Lanes3& a, __m128 s) { return {_mm_mul_ps(a.x, s), _mm_mul_ps(a.y, s), _mm_mul_ps(a.z, s)}; }

// Normalize(Vec3): a * (1 / length) where length > 0, a itself elsewhere.
Lanes3 Normalize(const Lanes3& a) {
    const __m128 length = _mm_sqrt_ps(Dot(a, a));
    const __m128 positive = _mm_cmpgt_ps(length, _mm_setzero_ps());
    const Lanes3 scaled = Scale(a, _mm_div_ps(_mm_set1_ps(1.0f), length));
    return {Select(positive, scaled.x, a.x), Select(positive, scaled.y, a.y), Select(positive, scaled.z, a.z)};
}

// sum + c * s per channel where `mask` is set, sum elsewhere (the lanes
// whose vertex skips this light).
void AddScaled(Lanes3* sum, const Vec4& c, __m128 s, __m128 mask) {
    sum->x = Select(mask, _mm_add_ps(sum->x, _mm_mul_ps(_mm_set1_ps(c.x), s)), sum->x);
    sum->y = Select(mask, _mm_add_ps(sum->y, _mm_mul_ps(_mm_set1_ps(c.y), s)), sum->y);
    sum->z = Select(mask, _mm_add_ps(sum->z, _mm_mul_ps(_mm_set1_ps(c.z), s)), sum->z);
}

// Saturate's MAXPS with 0, then MINPS with 1.
__m128 Saturate(__m128 v) { return _mm_min_ps(_mm_max_ps(v, _mm_setzero_ps()), _mm_set1_ps(1.0f)); }

// The four vertices' (r, g, b, a) from channel registers.
void StoreColors(__m128 r, __m128 g, __m128 b, __m128 a, Vec4* out0, Vec4* out1, Vec4* out2, Vec4* out3) {
    _MM_TRANSPOSE4_PS(r, g, b, a);
    _mm_storeu_ps(&out0->x, r);
    _mm_storeu_ps(&out1->x, g);
    _mm_storeu_ps(&out2->x, b);
    _mm_storeu_ps(&out3->x, a);
}

Lanes3 Gather(const LightingInput* inputs, Vec3 LightingInput::*member) {
    const Vec3& a = inputs[0].*member;
    const Vec3& b = inputs[1].*member;
    const Vec3& c = inputs[2].*member;
    const Vec3& d = inputs[3].*member;
    return {_mm_setr_ps(a.x, b.x, c.x, d.x), _mm_setr_ps(a.y, b.y, c.y, d.y), _mm_setr_ps(a.z, b.z, c.z, d.z)};
}

}  // namespace

void LightFourVertices(const LightingSetup& setup, const LightingInput* inputs, LitColors* out) {
    const D3DMATERIAL9& material = setup.material;
    // Every source is the material's color (CanLightFourVertices).
    const D3DCOLORVALUE& ca = material.Ambient;
    const D3DCOLORVALUE& cd = material.Diffuse;
    const D3DCOLORVALUE& cs = material.Specular;
    const D3DCOLORVALUE& ce = material.Emissive;

    const Lanes3 position = Gather(inputs, &LightingInput::position);
    const Lanes3 normal = Gather(inputs, &LightingInput::normal);
    const __m128 zero = _mm_setzero_ps(), one = _mm_set1_ps(1.0f);
    Lanes3 ambientSum{zero, zero, zero}, diffuseSum{zero, zero, zero}, specularSum{zero, zero, zero};
    // The vertex-to-eye direction, the same whichever light first needs it.
    const Lanes3 toEye = setup.localViewer
                             ? Normalize(Lanes3{_mm_xor_ps(position.x, _mm_set1_ps(-0.0f)),
                                                _mm_xor_ps(position.y, _mm_set1_ps(-0.0f)),
                                                _mm_xor_ps(position.z, _mm_set1_ps(-0.0f))})
                             : Lanes3{zero, zero, _mm_set1_ps(-1.0f)};
    const __m128 allLanes = _mm_castsi128_ps(_mm_set1_epi32(-1));
    for (const CameraSpaceLight& light : setup.lights) {
        Lanes3 toLight;
        __m128 scale;             // attenuation * spot (spot 1: no spot lights here)
        __m128 lit = allLanes;    // the lanes this light reaches
        if (light.type == D3DLIGHT_DIRECTIONAL) {
            toLight = {_mm_set1_ps(-light.direction.x), _mm_set1_ps(-light.direction.y),
                       _mm_set1_ps(-light.direction.z)};
            scale = _mm_mul_ps(one, one);  // attenuation 1 * spot 1
        } else {
            const Lanes3 offset{_mm_sub_ps(_mm_set1_ps(light.position.x), position.x),
                                _mm_sub_ps(_mm_set1_ps(light.position.y), position.y),
                                _mm_sub_ps(_mm_set1_ps(light.position.z), position.z)};
            const __m128 distance = _mm_sqrt_ps(Dot(offset, offset));
            // distance > range: nothing at all from this light (NaN compares false: lit).
            lit = _mm_andnot_ps(_mm_cmpgt_ps(distance, _mm_set1_ps(light.range)), allLanes);
            const __m128 positive = _mm_cmpgt_ps(distance, zero);
            const Lanes3 scaled = Scale(offset, _mm_div_ps(one, distance));
            toLight = {Select(positive, scaled.x, offset.x), Select(positive, scaled.y, offset.y),
                       Select(positive, scaled.z, offset.z)};
            // 1 / ((a0 + a1 d) + (a2 d) d)
            const __m128 denominator =
                _mm_add_ps(_mm_add_ps(_mm_set1_ps(light.attenuation0), _mm_mul_ps(_mm_set1_ps(light.attenuation1), distance)),
                           _mm_mul_ps(_mm_mul_ps(_mm_set1_ps(light.attenuation2), distance), distance));
            scale = _mm_mul_ps(_mm_div_ps(one, denominator), one);  // * spot 1
        }
        AddScaled(&ambientSum, light.ambient, scale, lit);
        const __m128 nDotL = Dot(normal, toLight);
        const __m128 front = _mm_and_ps(lit, _mm_cmpgt_ps(nDotL, zero));  // N.L > 0 (false for NaN)
        if (_mm_movemask_ps(front) == 0) continue;
        AddScaled(&diffuseSum, light.diffuse, _mm_mul_ps(nDotL, scale), front);
        if (!setup.specularEnable) continue;
        const Lanes3 halfway = Normalize(Lanes3{_mm_add_ps(toLight.x, toEye.x), _mm_add_ps(toLight.y, toEye.y),
                                                _mm_add_ps(toLight.z, toEye.z)});
        // std::max(N.H, 0.0f): 0 where N.H < 0, N.H itself otherwise (-0 and NaN too).
        const __m128 dot = Dot(normal, halfway);
        const __m128 nDotH = _mm_andnot_ps(_mm_cmplt_ps(dot, zero), dot);
        alignas(16) float base[4], power[4];
        _mm_store_ps(base, nDotH);
        const int frontLanes = _mm_movemask_ps(front);
        for (unsigned lane = 0; lane < 4; ++lane)
            power[lane] = (frontLanes >> lane & 1) ? std::pow(base[lane], material.Power) : 0.0f;
        AddScaled(&specularSum, light.specular, _mm_mul_ps(_mm_load_ps(power), scale), front);
    }

    // ca * (globalAmbient + ambientSum) + cd * diffuseSum + ce, then saturated;
    // alpha the diffuse source's, saturated.
    const Vec4& g = setup.globalAmbient;
    const __m128 r = _mm_add_ps(_mm_add_ps(_mm_mul_ps(_mm_set1_ps(ca.r), _mm_add_ps(_mm_set1_ps(g.x), ambientSum.x)),
                                           _mm_mul_ps(_mm_set1_ps(cd.r), diffuseSum.x)),
                                _mm_set1_ps(ce.r));
    const __m128 gr = _mm_add_ps(_mm_add_ps(_mm_mul_ps(_mm_set1_ps(ca.g), _mm_add_ps(_mm_set1_ps(g.y), ambientSum.y)),
                                            _mm_mul_ps(_mm_set1_ps(cd.g), diffuseSum.y)),
                                 _mm_set1_ps(ce.g));
    const __m128 b = _mm_add_ps(_mm_add_ps(_mm_mul_ps(_mm_set1_ps(ca.b), _mm_add_ps(_mm_set1_ps(g.z), ambientSum.z)),
                                           _mm_mul_ps(_mm_set1_ps(cd.b), diffuseSum.z)),
                                _mm_set1_ps(ce.b));
    StoreColors(Saturate(r), Saturate(gr), Saturate(b), Saturate(_mm_set1_ps(cd.a)), &out[0].diffuse,
                &out[1].diffuse, &out[2].diffuse, &out[3].diffuse);
    if (setup.specularEnable) {
        // cs * specularSum, alpha 0 (no vertex specular), saturated.
        StoreColors(Saturate(_mm_mul_ps(_mm_set1_ps(cs.r), specularSum.x)),
                    Saturate(_mm_mul_ps(_mm_set1_ps(cs.g), specularSum.y)),
                    Saturate(_mm_mul_ps(_mm_set1_ps(cs.b), specularSum.z)), Saturate(zero), &out[0].specular,
                    &out[1].specular, &out[2].specular, &out[3].specular);
    } else {
        for (unsigned i = 0; i < 4; ++i) out[i].specular = Vec4{0.0f, 0.0f, 0.0f, 0.0f};
    }
}
#else
void LightFourVertices(const LightingSetup& setup, const LightingInput* inputs, LitColors* out) {
    for (unsigned i = 0; i < 4; ++i) out[i] = LightVertex(setup, inputs[i]);
}
#endif

}  // namespace soft9
