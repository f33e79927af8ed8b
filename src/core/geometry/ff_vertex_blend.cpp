#include "core/geometry/ff_vertex_blend.h"

#include <cmath>

namespace soft9 {

namespace {

constexpr unsigned kWorldMatrixCount = 256;       // D3DTS_WORLDMATRIX(0..255)
constexpr unsigned kMaxBlendMatrices = 4;         // 3 weights + the implicit last one
constexpr float kNormalizedIndexScale = 255.0f;   // D3DCOLOR / UBYTE4N bytes arrive divided by 255

// How many weights BLENDWEIGHT supplies for a mode (D3DVERTEXBLENDFLAGS):
// 1..3WEIGHTS blend n + 1 matrices; DISABLE, 0WEIGHTS and TWEENING use one.
unsigned GivenWeights(DWORD mode) {
    return (mode == D3DVBF_1WEIGHTS || mode == D3DVBF_2WEIGHTS || mode == D3DVBF_3WEIGHTS) ? mode : 0u;
}

bool UsesMatrixIndices(const VertexBlendSetup& setup) {
    // DISABLE and TWEENING apply world 0 alone whatever the index state
    // (D3DVBF_DISABLE: "apply only the world matrix ... index value 0").
    return setup.indexed && setup.mode != D3DVBF_DISABLE && setup.mode != D3DVBF_TWEENING;
}

float Component(Vec4 v, unsigned i) {
    switch (i) {
        case 0: return v.x;
        case 1: return v.y;
        case 2: return v.z;
        default: return v.w;
    }
}

// One BLENDINDICES component as a matrix index, rounded and clamped to
// 0..255 (NaN gives 0).
unsigned MatrixIndex(float fetched, bool normalized) {
    const float value = normalized ? fetched * kNormalizedIndexScale : fetched;
    if (!(value > 0.0f)) return 0;
    if (value >= static_cast<float>(kWorldMatrixCount - 1)) return kWorldMatrixCount - 1;
    return static_cast<unsigned>(std::lround(value));
}

}  // namespace

VertexBlendSetup BuildVertexBlendSetup(DWORD mode, bool indexed, float tweenFactor, const D3DMATRIX* world256,
                                       const D3DMATRIX& view) {
    VertexBlendSetup setup;
    setup.mode = mode;
    setup.indexed = indexed;
    setup.tweenFactor = tweenFactor;
    // Matrices the mode can reach: any of 256 through indices, else the
    // first n + 1.
    const unsigned reachable = UsesMatrixIndices(setup) ? kWorldMatrixCount : GivenWeights(mode) + 1;
    setup.worldView.resize(reachable);
    setup.normalMatrix.resize(reachable);
    for (unsigned i = 0; i < reachable; ++i) {
        setup.worldView[i] = Multiply(world256[i], view);
        // Normals go through the inverse transpose of world * view (D3D9
        // "Camera Space Transformations"); a singular matrix gives zero.
        setup.normalMatrix[i] = Transpose(Inverse(setup.worldView[i]));
    }
    return setup;
}

// D3D9 "Geometry Blending" / "Indexed Vertex Blending":
//   V = sum_i b_i * (V_model * M[Index_i]), the last weight being
//   1 - (sum of the others); normals likewise with each matrix's inverse
//   transpose ("weighted in the same way as the vertex position").
// D3D9 "Vertex Tweening": POSITION = POSITION1 * (1 - TWEENFACTOR) +
//   POSITION2 * TWEENFACTOR (our POSITION0 / POSITION1), the same for
//   normals, then world 0 (spec partA2 R-A2.28.4 [TEST]).
CameraSpaceGeometry BlendVertex(const VertexBlendSetup& setup, const Vec4* inputs) {
    Vec3 position = Xyz(inputs[kFfPosition0]);
    Vec3 normal = Xyz(inputs[kFfNormal0]);

    const unsigned given = GivenWeights(setup.mode);
    const bool useIndices = UsesMatrixIndices(setup);
    if (given == 0 && !useIndices && setup.mode != D3DVBF_TWEENING && !setup.worldView.empty()) {
        // One matrix, weight 1 (no blending: the usual draw). The loop
        // below would give 0 + t * 1.0f per component, which is t + 0.0f
        // bit for bit (x * 1.0f is x; adding +0 turns -0 into +0, as the
        // sum from zero does), without its tables of weights and indices.
        const Vec3 zero{0.0f, 0.0f, 0.0f};
        return {zero + Xyz(TransformPoint(position, setup.worldView[0])),
                zero + TransformDirection(normal, setup.normalMatrix[0])};
    }

    if (setup.mode == D3DVBF_TWEENING) {
        const float t = setup.tweenFactor;
        position = Xyz(Lerp(inputs[kFfPosition0], inputs[kFfPosition1], t));
        normal = Xyz(Lerp(inputs[kFfNormal0], inputs[kFfNormal1], t));
    }

    float weights[kMaxBlendMatrices];
    unsigned matrices[kMaxBlendMatrices];
    float sum = 0.0f;
    for (unsigned i = 0; i < given; ++i) {
        weights[i] = Component(inputs[kFfBlendWeight], i);
        sum += weights[i];
    }
    weights[given] = 1.0f - sum;
    for (unsigned i = 0; i <= given; ++i) {
        matrices[i] = useIndices ? MatrixIndex(Component(inputs[kFfBlendIndices], i), setup.indicesAreNormalized) : i;
    }

    CameraSpaceGeometry result{{0.0f, 0.0f, 0.0f}, {0.0f, 0.0f, 0.0f}};
    for (unsigned i = 0; i <= given; ++i) {
        // A setup built for fewer matrices than the vertex names (a caller
        // that changed the mode after building) falls back to world 0
        // rather than reading past the table.
        const unsigned m = matrices[i] < setup.worldView.size() ? matrices[i] : 0u;
        result.position = result.position + Xyz(TransformPoint(position, setup.worldView[m])) * weights[i];
        result.normal = result.normal + TransformDirection(normal, setup.normalMatrix[m]) * weights[i];
    }
    return result;
}

}  // namespace soft9
