#include "api/draw_state.h"

#include "core/geometry/ff_input_slot.h"

#include <algorithm>

namespace soft9 {

Vec4 ColorToVec4(D3DCOLOR color) {
    return {float((color >> 16) & 0xff) / 255.0f, float((color >> 8) & 0xff) / 255.0f, float(color & 0xff) / 255.0f,
            float(color >> 24) / 255.0f};
}

D3DCOLOR Vec4ToColor(Vec4 color) {
    const auto byte = [](float value) {
        const float clamped = value > 0.0f ? (value < 1.0f ? value : 1.0f) : 0.0f;  // NaN gives 0
        return DWORD(clamped * 255.0f + 0.5f);
    };
    return (byte(color.w) << 24) | (byte(color.x) << 16) | (byte(color.y) << 8) | byte(color.z);
}

InputLayout BuildFfInputLayout(const VertexDeclaration& declaration, FfVertexSetup* setup) {
    InputLayout layout;
    setup->presentInputs = 0;
    for (unsigned& components : setup->texCoordComponents) components = 0;
    const D3DVERTEXELEMENT9* elements = declaration.Elements();
    for (UINT i = 0; i < declaration.ElementCount(); ++i) {
        const D3DVERTEXELEMENT9& element = elements[i];
        // Tessellator methods (issue 4 leaves patches unsupported: the caps
        // claim no RTPATCHES/NPATCHES) and UNUSED elements read nothing.
        if (element.Method != D3DDECLMETHOD_DEFAULT || element.Type == D3DDECLTYPE_UNUSED) continue;
        const unsigned slot = FfInputSlotFor(element.Usage, element.UsageIndex);
        if (slot >= kFfInputCount) continue;
        layout.elements.push_back(InputElement{uint8_t(element.Stream), uint16_t(element.Offset),
                                               uint8_t(element.Type), uint8_t(slot)});
        setup->presentInputs |= 1u << slot;
        if (slot >= kFfTexCoord0 && slot < kFfTexCoord0 + kMaxTextureCoordinateSets)
            setup->texCoordComponents[slot - kFfTexCoord0] = DeclTypeComponents(element.Type);
        if (slot == kFfBlendIndices)
            setup->blend.indicesAreNormalized =
                element.Type == D3DDECLTYPE_D3DCOLOR || element.Type == D3DDECLTYPE_UBYTE4N;
    }
    setup->pretransformed = (setup->presentInputs >> kFfPositionT) & 1u;
    return layout;
}

namespace {

LightingSetup BuildLightingSetup(const DrawStateView& state) {
    const DWORD* rs = state.renderStates;
    LightingSetup lighting;
    lighting.globalAmbient = ColorToVec4(rs[D3DRS_AMBIENT]);
    lighting.material = state.fixedFunction.material;
    lighting.colorVertex = rs[D3DRS_COLORVERTEX] != FALSE;
    lighting.diffuseSource = rs[D3DRS_DIFFUSEMATERIALSOURCE];
    lighting.specularSource = rs[D3DRS_SPECULARMATERIALSOURCE];
    lighting.ambientSource = rs[D3DRS_AMBIENTMATERIALSOURCE];
    lighting.emissiveSource = rs[D3DRS_EMISSIVEMATERIALSOURCE];
    lighting.localViewer = rs[D3DRS_LOCALVIEWER] != FALSE;
    lighting.specularEnable = rs[D3DRS_SPECULARENABLE] != FALSE;
    for (const auto& [index, slot] : state.fixedFunction.lights) {
        if (slot.enabled) lighting.lights.push_back(ToCameraSpace(slot.light, state.fixedFunction.view));
    }
    return lighting;
}

bool GeneratesFromCameraNormal(DWORD texCoordIndex) {
    const DWORD mode = texCoordIndex & 0xffff0000u;
    return mode == D3DTSS_TCI_CAMERASPACENORMAL || mode == D3DTSS_TCI_CAMERASPACEREFLECTIONVECTOR ||
           mode == D3DTSS_TCI_SPHEREMAP;
}

}  // namespace

void BuildFfVertexSetup(const DrawStateView& state, const VertexDeclaration& declaration, FfVertexSetup* setup) {
    (void)declaration;
    const DWORD* rs = state.renderStates;
    const FixedFunctionState& ff = state.fixedFunction;

    // Pre-transformed vertices are not transformed: no matrices to
    // multiply and invert (the inverse is per draw and matrix).
    if (!setup->pretransformed) {
        const bool indicesAreNormalized = setup->blend.indicesAreNormalized;
        setup->blend = BuildVertexBlendSetup(rs[D3DRS_VERTEXBLEND], rs[D3DRS_INDEXEDVERTEXBLENDENABLE] != FALSE,
                                             RenderStateFloat(rs[D3DRS_TWEENFACTOR]), ff.world.data(), ff.view);
        setup->blend.indicesAreNormalized = indicesAreNormalized;
    }
    setup->projection = ff.projection;
    setup->normalizeNormals = rs[D3DRS_NORMALIZENORMALS] != FALSE;

    // Pre-transformed vertices are never lit (spec partC C.16.3).
    setup->lighting = rs[D3DRS_LIGHTING] != FALSE && !setup->pretransformed;
    if (setup->lighting) setup->lightingSetup = BuildLightingSetup(state);

    setup->fog.enabled = rs[D3DRS_FOGENABLE] != FALSE;
    setup->fog.vertexMode = rs[D3DRS_FOGVERTEXMODE];
    setup->fog.tableMode = rs[D3DRS_FOGTABLEMODE];
    setup->fog.rangeFog = rs[D3DRS_RANGEFOGENABLE] != FALSE;
    setup->fog.start = RenderStateFloat(rs[D3DRS_FOGSTART]);
    setup->fog.end = RenderStateFloat(rs[D3DRS_FOGEND]);
    setup->fog.density = RenderStateFloat(rs[D3DRS_FOGDENSITY]);

    setup->pointSize.size = RenderStateFloat(rs[D3DRS_POINTSIZE]);
    setup->pointSize.minimum = RenderStateFloat(rs[D3DRS_POINTSIZE_MIN]);
    // POINTSIZE_MAX is capped by the device's MaxPointSize.
    setup->pointSize.maximum = std::min(RenderStateFloat(rs[D3DRS_POINTSIZE_MAX]), state.caps.MaxPointSize);
    setup->pointSize.scaleEnable = rs[D3DRS_POINTSCALEENABLE] != FALSE && !setup->pretransformed;
    setup->pointSize.scaleA = RenderStateFloat(rs[D3DRS_POINTSCALE_A]);
    setup->pointSize.scaleB = RenderStateFloat(rs[D3DRS_POINTSCALE_B]);
    setup->pointSize.scaleC = RenderStateFloat(rs[D3DRS_POINTSCALE_C]);
    setup->pointSize.viewportHeight = float(state.viewport.Height);

    setup->stageCount = kMaxTextureCoordinateSets;
    setup->needsCameraNormal = false;
    for (unsigned stage = 0; stage < kMaxTextureCoordinateSets; ++stage) {
        TexCoordStageSetup& out = setup->stages[stage];
        out.texCoordIndex = state.textureStages.stages[stage][D3DTSS_TEXCOORDINDEX];
        out.transformFlags = state.textureStages.stages[stage][D3DTSS_TEXTURETRANSFORMFLAGS];
        out.transform = ff.texture[stage];
        out.localViewer = rs[D3DRS_LOCALVIEWER] != FALSE;
        setup->needsCameraNormal |= GeneratesFromCameraNormal(out.texCoordIndex);
    }
}

GeometrySettings BuildGeometrySettings(const DrawStateView& state, bool pretransformed, bool vertexShader) {
    const DWORD* rs = state.renderStates;
    GeometrySettings settings;
    settings.viewport = state.viewport;
    settings.cullMode = rs[D3DRS_CULLMODE];
    settings.clipping = rs[D3DRS_CLIPPING] != FALSE;
    settings.pretransformed = pretransformed;
    settings.guardBandLeft = state.caps.GuardBandLeft;
    settings.guardBandTop = state.caps.GuardBandTop;
    settings.guardBandRight = state.caps.GuardBandRight;
    settings.guardBandBottom = state.caps.GuardBandBottom;
    settings.userClipPlaneMask = rs[D3DRS_CLIPPLANEENABLE] & ((1u << std::min(state.caps.MaxUserClipPlanes, kUserClipPlanes)) - 1);
    if (settings.userClipPlaneMask != 0 && vertexShader) {
        // "When the programmable pipeline is used, the plane is in clip
        // space" (IDirect3DDevice9::SetClipPlane).
        for (unsigned i = 0; i < kUserClipPlanes; ++i) {
            const auto& p = state.fixedFunction.clipPlanes[i];
            settings.userClipPlanes[i] = Vec4{p[0], p[1], p[2], p[3]};
        }
    } else if (settings.userClipPlaneMask != 0) {
        // Fixed function takes clip planes in world space (SetClipPlane);
        // a world-space plane p keeps dot(p, x_world) >= 0, and x_world =
        // x_clip * inverse(View * Projection), so the clip-space plane is
        // p * transpose(inverse(View * Projection)).
        const D3DMATRIX toClip = Multiply(state.fixedFunction.view, state.fixedFunction.projection);
        const D3DMATRIX planeTransform = Transpose(Inverse(toClip));
        for (unsigned i = 0; i < kUserClipPlanes; ++i) {
            const auto& p = state.fixedFunction.clipPlanes[i];
            settings.userClipPlanes[i] = Transform(Vec4{p[0], p[1], p[2], p[3]}, planeTransform);
        }
    }
    return settings;
}

}  // namespace soft9
