#include "core/geometry/ff_vertex_program.h"

#include <algorithm>

namespace soft9 {

namespace {

constexpr Vec4 kDefaultInput{0.0f, 0.0f, 0.0f, 1.0f};

bool Has(const FfVertexSetup& setup, unsigned slot) { return (setup.presentInputs >> slot) & 1u; }

LightingInput VertexColorInputs(const FfVertexSetup& setup, const Vec4* inputs) {
    LightingInput input;
    input.hasDiffuse = Has(setup, kFfDiffuse);
    input.hasSpecular = Has(setup, kFfSpecular);
    input.diffuse = inputs[kFfDiffuse];
    input.specular = inputs[kFfSpecular];
    return input;
}

// Pre-transformed vertices bypass transformation, lighting and texture
// coordinate generation (spec partC C.16.3, partB1 B1.6): position, colors
// and coordinate sets go to the rasterizer as given. Their fog factor is
// the specular alpha when fog is on and no table fog is chosen (spec
// partB2: "fog from specular alpha for pre-transformed vertices").
void RunPretransformed(const FfVertexSetup& setup, const Vec4* inputs, ProcessedVertex* out) {
    out->position = inputs[kFfPositionT];
    const LitColors colors = UnlitVertexColors(VertexColorInputs(setup, inputs));
    out->varyings[kVaryingDiffuse] = colors.diffuse;
    out->varyings[kVaryingSpecular] = colors.specular;
    const bool vertexFog = setup.fog.enabled && setup.fog.tableMode == D3DFOG_NONE;
    out->varyings[kVaryingFog] = {vertexFog ? colors.specular.w : 1.0f, 0.0f, 0.0f, 1.0f};
    for (unsigned stage = 0; stage < setup.stageCount; ++stage) {
        const DWORD set = setup.stages[stage].texCoordIndex & 0xffff;
        out->varyings[kVaryingTexCoord0 + stage] = set < kMaxTextureCoordinateSets ? inputs[kFfTexCoord0 + set]
                                                                                    : kDefaultInput;
    }
    const float size = PointSize(setup.pointSize, Has(setup, kFfPointSize), inputs[kFfPointSize].x, Vec3{0, 0, 0});
    out->varyings[kVaryingPointSize] = {size, 0.0f, 0.0f, 1.0f};
}

}  // namespace

void RunFfVertexProgramWithoutColors(const FfVertexSetup& setup, const Vec4* inputs, ProcessedVertex* out,
                                     LightingInput* lighting) {
    for (Vec4& varying : out->varyings) varying = kDefaultInput;
    const CameraSpaceGeometry camera = BlendVertex(setup.blend, inputs);
    out->position = Transform(Vec4{camera.position.x, camera.position.y, camera.position.z, 1.0f}, setup.projection);

    // NORMALIZENORMALS FALSE leaves the length a scaled world matrix gives
    // (spec partC R-C.34.4): lighting sees it as is.
    const Vec3 normal = setup.normalizeNormals ? Normalize(camera.normal) : camera.normal;
    *lighting = VertexColorInputs(setup, inputs);
    lighting->position = camera.position;
    lighting->normal = normal;
    lighting->hasNormal = Has(setup, kFfNormal0);

    out->varyings[kVaryingFog] = {VertexFogFactor(setup.fog, camera.position), 0.0f, 0.0f, 1.0f};

    if (setup.stageCount > 0) {
        TexGenInput texGen;
        texGen.cameraPosition = camera.position;
        texGen.cameraNormal = setup.needsCameraNormal ? Normalize(camera.normal) : camera.normal;
        texGen.texCoords = inputs + kFfTexCoord0;
        texGen.texCoordComponents = setup.texCoordComponents;
        for (unsigned stage = 0; stage < setup.stageCount; ++stage)
            out->varyings[kVaryingTexCoord0 + stage] = StageTexCoord(setup.stages[stage], texGen);
    }

    const float size = PointSize(setup.pointSize, Has(setup, kFfPointSize), inputs[kFfPointSize].x, camera.position);
    out->varyings[kVaryingPointSize] = {size, 0.0f, 0.0f, 1.0f};
}

void RunFfVertexProgram(const FfVertexSetup& setup, const Vec4* inputs, ProcessedVertex* out) {
    if (setup.pretransformed) {
        for (Vec4& varying : out->varyings) varying = kDefaultInput;
        RunPretransformed(setup, inputs, out);
        return;
    }
    LightingInput lighting;
    RunFfVertexProgramWithoutColors(setup, inputs, out, &lighting);
    const LitColors colors = setup.lighting ? LightVertex(setup.lightingSetup, lighting) : UnlitVertexColors(lighting);
    out->varyings[kVaryingDiffuse] = colors.diffuse;
    out->varyings[kVaryingSpecular] = colors.specular;
}

}  // namespace soft9
