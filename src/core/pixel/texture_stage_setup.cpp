// Turns the D3DTSS_* values into TextureStageSetup (rules in the header).
#include "core/pixel/texture_stage_setup.h"

#include <cstring>

namespace soft9 {

namespace {

float DwordAsFloat(DWORD value) {
    float f;
    std::memcpy(&f, &value, sizeof f);
    return f;
}

// COMPLEMENT, then ALPHAREPLICATE, on every pixel of colors.
void ApplyArgumentModifiers(bool complement, bool alphaReplicate, StageColors& colors) {
    for (unsigned c = 0; c < 4; ++c) {
        float* channel = colors.Channel(c);
        if (complement)
            for (unsigned i = 0; i < kTextureStageLanes; ++i) channel[i] = 1.0f - channel[i];
    }
    if (alphaReplicate) {
        for (unsigned i = 0; i < kTextureStageLanes; ++i) colors.r[i] = colors.g[i] = colors.b[i] = colors.a[i];
    }
}

struct StageContext {
    unsigned stage;
    bool textureBound;
    D3DCOLOR textureFactor;
    D3DCOLOR stageConstant;
};

StageArgument ResolveArgument(DWORD value, const StageContext& context) {
    StageArgument argument;
    argument.complement = (value & D3DTA_COMPLEMENT) != 0;
    argument.alphaReplicate = (value & D3DTA_ALPHAREPLICATE) != 0;
    switch (value & D3DTA_SELECTMASK) {
    case D3DTA_DIFFUSE:
        argument.source = StageArgumentSource::Diffuse;
        break;
    case D3DTA_CURRENT:
        argument.source = StageArgumentSource::Current;
        break;
    case D3DTA_TEXTURE:
        // No texture: D3DTA_DIFFUSE (D3DTSS_COLORARG1 / ALPHAARG1 reference).
        argument.source = context.textureBound ? StageArgumentSource::Texture : StageArgumentSource::Diffuse;
        break;
    case D3DTA_TFACTOR:
    case D3DTA_CONSTANT: {
        argument.source = StageArgumentSource::Constant;
        const D3DCOLOR color = (value & D3DTA_SELECTMASK) == D3DTA_TFACTOR ? context.textureFactor
                                                                           : context.stageConstant;
        argument.constant = BroadcastStageColor(color);
        ApplyArgumentModifiers(argument.complement, argument.alphaReplicate, argument.constant);
        argument.complement = argument.alphaReplicate = false;  // folded into the value
        break;
    }
    case D3DTA_SPECULAR:
        argument.source = StageArgumentSource::Specular;
        break;
    case D3DTA_TEMP:
        argument.source = StageArgumentSource::Temp;
        break;
    default:
        argument.source = StageArgumentSource::Current;  // not a D3DTA value
        break;
    }
    return argument;
}

BlendAlphaSource BlendAlphaOf(D3DTEXTUREOP op, bool textureBound) {
    switch (op) {
    case D3DTOP_BLENDDIFFUSEALPHA:
        return BlendAlphaSource::Diffuse;
    case D3DTOP_BLENDTEXTUREALPHA:
    case D3DTOP_BLENDTEXTUREALPHAPM:
        // The stage's texture; without one, the diffuse color stands in for
        // it as for a D3DTA_TEXTURE argument.
        return textureBound ? BlendAlphaSource::Texture : BlendAlphaSource::Diffuse;
    case D3DTOP_BLENDFACTORALPHA:
        return BlendAlphaSource::TextureFactor;
    case D3DTOP_BLENDCURRENTALPHA:
        return BlendAlphaSource::Current;
    default:
        return BlendAlphaSource::None;
    }
}

bool IsDefinedTextureOp(DWORD op) { return op >= D3DTOP_DISABLE && op <= D3DTOP_LERP; }

// Whether the stage ends the cascade (the stage itself not run).
bool EndsCascade(const std::array<DWORD, kTextureStageStateCount>& s, bool textureBound) {
    const DWORD colorOp = s[D3DTSS_COLOROP];
    if (!IsDefinedTextureOp(colorOp) || colorOp == D3DTOP_DISABLE) return true;
    const bool arg1IsTexture = (s[D3DTSS_COLORARG1] & D3DTA_SELECTMASK) == D3DTA_TEXTURE;
    return !textureBound && arg1IsTexture && colorOp != D3DTOP_SELECTARG2;
}

uint8_t ArgumentsRead(D3DTEXTUREOP op) {
    uint8_t reads = 0;
    for (unsigned a = 0; a < 3; ++a)
        if (TextureOpReadsArgument(op, a)) reads |= uint8_t(1u << a);
    return reads;
}

int8_t PlainSelection(D3DTEXTUREOP op, const StageArgument (&arguments)[3]) {
    const int index = op == D3DTOP_SELECTARG1 ? 1 : op == D3DTOP_SELECTARG2 ? 2 : -1;
    if (index < 0 || arguments[index].complement || arguments[index].alphaReplicate) return -1;
    return int8_t(index);
}

bool PlainModulation(D3DTEXTUREOP op, const StageArgument (&arguments)[3]) {
    return op == D3DTOP_MODULATE && !arguments[1].complement && !arguments[1].alphaReplicate &&
           !arguments[2].complement && !arguments[2].alphaReplicate;
}

}  // namespace

TextureStageSetup BuildTextureStageSetup(const TextureStageStateValues& stageStates, D3DCOLOR textureFactor,
                                         unsigned boundTextureMask) {
    TextureStageSetup setup;
    setup.textureFactor = BroadcastStageColor(textureFactor);

    unsigned count = 0;
    while (count < kTextureStageCount && !EndsCascade(stageStates[count], (boundTextureMask >> count) & 1u)) ++count;
    setup.stageCount = count;

    for (unsigned s = 0; s < count; ++s) {
        const auto& states = stageStates[s];
        const bool textureBound = (boundTextureMask >> s) & 1u;
        const StageContext context{s, textureBound, textureFactor, D3DCOLOR(states[D3DTSS_CONSTANT])};
        TextureStage& stage = setup.stages[s];
        bool readsTexture = false;

        auto noteArgument = [&](const StageArgument& argument) {
            readsTexture |= argument.source == StageArgumentSource::Texture;
            setup.readsSpecular |= argument.source == StageArgumentSource::Specular;
            setup.usesTemp |= argument.source == StageArgumentSource::Temp;
        };

        const D3DTEXTUREOP colorOp = D3DTEXTUREOP(states[D3DTSS_COLOROP]);
        if (IsBumpTextureOp(colorOp)) {
            stage.bump = true;
            stage.bumpEnvironment.m00 = DwordAsFloat(states[D3DTSS_BUMPENVMAT00]);
            stage.bumpEnvironment.m01 = DwordAsFloat(states[D3DTSS_BUMPENVMAT01]);
            stage.bumpEnvironment.m10 = DwordAsFloat(states[D3DTSS_BUMPENVMAT10]);
            stage.bumpEnvironment.m11 = DwordAsFloat(states[D3DTSS_BUMPENVMAT11]);
            stage.bumpEnvironment.luminanceScale = DwordAsFloat(states[D3DTSS_BUMPENVLSCALE]);
            stage.bumpEnvironment.luminanceOffset = DwordAsFloat(states[D3DTSS_BUMPENVLOFFSET]);
            stage.bumpEnvironment.luminance = colorOp == D3DTOP_BUMPENVMAPLUMINANCE;
            // Its texel is the du/dv map; without a texture there is nothing
            // to perturb with, and the next stage samples as usual.
            if (textureBound) {
                setup.textureReadMask |= 1u << s;
                if (s + 1 < kTextureStageCount) setup.stages[s + 1].perturbedByPreviousStage = true;
            }
            continue;
        }

        stage.colorOp = colorOp;
        const DWORD argumentStates[3] = {states[D3DTSS_COLORARG0], states[D3DTSS_COLORARG1],
                                         states[D3DTSS_COLORARG2]};
        for (unsigned a = 0; a < 3; ++a) {
            if (!TextureOpReadsArgument(colorOp, a)) continue;
            stage.colorArgument[a] = ResolveArgument(argumentStates[a], context);
            noteArgument(stage.colorArgument[a]);
        }
        stage.colorBlendAlpha = BlendAlphaOf(colorOp, textureBound);

        // DOTPRODUCT3 as the color operation writes the alpha too, so the
        // alpha operation is not evaluated.
        const DWORD alphaOpValue = states[D3DTSS_ALPHAOP];
        const D3DTEXTUREOP alphaOp = D3DTEXTUREOP(alphaOpValue);
        if (colorOp == D3DTOP_DOTPRODUCT3) {
            stage.alphaOp = D3DTOP_DOTPRODUCT3;
        } else if (!IsDefinedTextureOp(alphaOpValue) || !IsBlendTextureOp(alphaOp)) {
            // DISABLE (undefined with the color enabled), a bump op or no
            // D3DTEXTUREOP at all: keep the CURRENT alpha.
            stage.alphaOp = D3DTOP_SELECTARG1;
            stage.alphaArgument[1] = StageArgument{};
        } else {
            stage.alphaOp = alphaOp;
            const DWORD alphaArgumentStates[3] = {states[D3DTSS_ALPHAARG0], states[D3DTSS_ALPHAARG1],
                                                  states[D3DTSS_ALPHAARG2]};
            for (unsigned a = 0; a < 3; ++a) {
                if (!TextureOpReadsArgument(alphaOp, a)) continue;
                stage.alphaArgument[a] = ResolveArgument(alphaArgumentStates[a], context);
                noteArgument(stage.alphaArgument[a]);
            }
            stage.alphaBlendAlpha = BlendAlphaOf(alphaOp, textureBound);
        }

        readsTexture |= stage.colorBlendAlpha == BlendAlphaSource::Texture ||
                        stage.alphaBlendAlpha == BlendAlphaSource::Texture;
        if (readsTexture) setup.textureReadMask |= 1u << s;

        if (colorOp == D3DTOP_PREMODULATE || stage.alphaOp == D3DTOP_PREMODULATE) {
            const bool nextBound = s + 1 < kTextureStageCount && ((boundTextureMask >> (s + 1)) & 1u);
            stage.readsNextTexture = nextBound;
            if (nextBound) setup.textureReadMask |= 1u << (s + 1);
        }

        stage.colorReads = ArgumentsRead(stage.colorOp);
        stage.alphaReads = ArgumentsRead(stage.alphaOp);
        stage.colorSelects = PlainSelection(stage.colorOp, stage.colorArgument);
        stage.alphaSelects = PlainSelection(stage.alphaOp, stage.alphaArgument);
        stage.colorModulates = PlainModulation(stage.colorOp, stage.colorArgument);
        stage.alphaModulates = PlainModulation(stage.alphaOp, stage.alphaArgument);

        stage.resultToTemp = (states[D3DTSS_RESULTARG] & D3DTA_SELECTMASK) == D3DTA_TEMP;
        setup.usesTemp |= stage.resultToTemp;
    }
    const TextureStage& first = setup.stages[0];
    setup.singleSelection = count == 1 && !first.bump && first.colorSelects >= 0 && first.alphaSelects >= 0 &&
                            !first.resultToTemp;
    return setup;
}

}  // namespace soft9
