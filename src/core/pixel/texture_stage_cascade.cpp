// The cascade loop: one switch per stage and operation per quad (in
// ApplyTextureOp), branch-free loops over the quad's pixels inside.
#include "core/pixel/texture_stage_cascade.h"

#include "core/raster/quad_simd.h"

#include <algorithm>

namespace soft9 {

namespace {

constexpr unsigned kLanes = kTextureStageLanes;

struct CascadeRegisters {
    const TextureStageQuadInputs& inputs;
    const StageColors* current;
    const StageColors* temp;
};

// Inlined: the cascade calls it twice per operation and quad, and the call
// cost more than the switch.
inline __attribute__((always_inline)) const StageColors* SourceColors(const StageArgument& argument, unsigned stage,
                                                                      const CascadeRegisters& registers) {
    switch (argument.source) {
    case StageArgumentSource::Diffuse:
        return registers.inputs.diffuse;
    case StageArgumentSource::Current:
        return registers.current;
    case StageArgumentSource::Texture:
        return registers.inputs.texture[stage];
    case StageArgumentSource::Specular:
        return registers.inputs.specular;
    case StageArgumentSource::Temp:
        return registers.temp;
    case StageArgumentSource::Constant:
        return &argument.constant;
    }
    return registers.current;
}

// The argument's value: the source itself, or a modified copy in scratch.
const StageColors* ArgumentColors(const StageArgument& argument, unsigned stage, const CascadeRegisters& registers,
                                  StageColors& scratch) {
    const StageColors* source = SourceColors(argument, stage, registers);
    if (!argument.complement && !argument.alphaReplicate) return source;
    // COMPLEMENT first, then ALPHAREPLICATE copies the (complemented) alpha.
    float alpha[kLanes];
    const float complementBias = argument.complement ? 1.0f : 0.0f;
    const float complementSign = argument.complement ? -1.0f : 1.0f;
    for (unsigned i = 0; i < kLanes; ++i) alpha[i] = complementBias + complementSign * source->a[i];
    for (unsigned c = 0; c < 3; ++c) {
        float value[kLanes];  // local, so the loop vectorizes (no aliasing)
        if (argument.alphaReplicate) {
            std::copy(alpha, alpha + kLanes, value);
        } else {
            const float* in = source->Channel(c);
            for (unsigned i = 0; i < kLanes; ++i) value[i] = complementBias + complementSign * in[i];
        }
        std::copy(value, value + kLanes, scratch.Channel(c));
    }
    std::copy(alpha, alpha + kLanes, scratch.a);
    return &scratch;
}

const float* BlendAlpha(BlendAlphaSource source, unsigned stage, const TextureStageSetup& setup,
                        const CascadeRegisters& registers) {
    switch (source) {
    case BlendAlphaSource::Diffuse:
        return registers.inputs.diffuse->a;
    case BlendAlphaSource::Texture:
        return registers.inputs.texture[stage]->a;
    case BlendAlphaSource::TextureFactor:
        return setup.textureFactor.a;
    case BlendAlphaSource::Current:
        return registers.current->a;
    case BlendAlphaSource::None:
        break;
    }
    return nullptr;
}

TextureOpInputs OperationInputs(D3DTEXTUREOP op, uint8_t reads, const StageArgument (&arguments)[3],
                                BlendAlphaSource blendAlpha, const TextureStage& stage, unsigned s,
                                const TextureStageSetup& setup, const CascadeRegisters& registers,
                                StageColors (&scratch)[3]) {
    TextureOpInputs inputs;
    for (unsigned a = 0; a < 3; ++a)
        if ((reads >> a) & 1u) inputs.argument[a] = ArgumentColors(arguments[a], s, registers, scratch[a]);
    inputs.blendAlpha = BlendAlpha(blendAlpha, s, setup, registers);
    if (op == D3DTOP_PREMODULATE && stage.readsNextTexture) inputs.nextTexture = registers.inputs.texture[s + 1];
    return inputs;
}

// SELECTARG of an unmodified argument: its channels [first, end) saturated,
// the same expression ApplyTextureOp evaluates (std::clamp, which
// ClampUnitFour gives bit for bit), without the
// generic operation's argument and channel dispatch.
void SelectChannels(const StageColors& source, unsigned first, unsigned end, StageColors& out) {
    for (unsigned c = first; c < end; ++c) ClampUnitFour(source.Channel(c), out.Channel(c));
}

// Any other operation: ApplyTextureOp on the resolved arguments. Out of
// line, so that the shortcuts below inline into the cascade loop small.
__attribute__((noinline)) void RunGeneralOperation(D3DTEXTUREOP op, uint8_t reads, const StageArgument (&arguments)[3],
                                                   BlendAlphaSource blendAlpha, const TextureStage& stage, unsigned s,
                                                   const TextureStageSetup& setup, const CascadeRegisters& registers,
                                                   unsigned first, unsigned end, StageColors& result) {
    StageColors scratch[3];
    const TextureOpInputs inputs = OperationInputs(op, reads, arguments, blendAlpha, stage, s, setup, registers, scratch);
    ApplyTextureOp(op, inputs, first, end, result);
}

}  // namespace

PreparedTextureStageCascade::PreparedTextureStageCascade(const TextureStageSetup& setup,
                                                         const TextureStageQuadInputs& inputs)
    : setup_(setup), inputs_(inputs) {
    // CURRENT at stage 0 is the diffuse color; stage results alternate
    // between two buffers, so CURRENT is never copied.
    const StageColors* current = inputs_.diffuse;
    unsigned next = 0;
    const CascadeRegisters registers{inputs_, nullptr, &temp_};
    const auto resolve = [&](int8_t selects, bool modulates, const StageArgument (&arguments)[3], unsigned s) {
        Operation operation{Kind::General, nullptr, nullptr};
        const CascadeRegisters at{registers.inputs, current, registers.temp};
        if (selects >= 0) {
            operation.kind = Kind::Select;
            operation.x1 = SourceColors(arguments[selects], s, at);
        } else if (modulates) {
            operation.kind = Kind::Modulate;
            operation.x1 = SourceColors(arguments[1], s, at);
            operation.x2 = SourceColors(arguments[2], s, at);
        }
        return operation;
    };
    for (unsigned s = 0; s < setup.stageCount; ++s) {
        const TextureStage& stage = setup.stages[s];
        if (stage.bump) continue;  // perturbs the next stage's sampling only
        Step& step = steps_[stepCount_++];
        step = Step{};
        step.stage = s;
        step.current = current;
        step.result = &results_[next];
        step.color = resolve(stage.colorSelects, stage.colorModulates, stage.colorArgument, s);
        step.dotProduct = stage.colorOp == D3DTOP_DOTPRODUCT3;
        if (!step.dotProduct) step.alpha = resolve(stage.alphaSelects, stage.alphaModulates, stage.alphaArgument, s);
        step.toTemp = stage.resultToTemp;
        if (!step.toTemp) {
            current = step.result;
            next ^= 1;
        }
    }
    output_ = current;
}

namespace {

// One resolved operation on channels [first, end): the shortcuts of
// RunOperation with their sources looked up already.
template <typename Operation>
inline __attribute__((always_inline)) void RunResolved(const Operation& operation, unsigned first, unsigned end,
                                                       StageColors& result) {
    if (operation.kind == decltype(operation.kind)::Modulate) {
        // MODULATE of unmodified arguments: ApplyTextureOp's x1 * x2, saturated.
        for (unsigned c = first; c < end; ++c)
            MultiplyClampUnitFour(operation.x1->Channel(c), operation.x2->Channel(c), result.Channel(c));
    } else {
        SelectChannels(*operation.x1, first, end, result);
    }
}

}  // namespace

const StageColors& PreparedTextureStageCascade::Run() {
    // TEMP starts as (0, 0, 0, 0) at every pixel; only read when some stage uses it.
    if (setup_.usesTemp) temp_ = BroadcastStageColor(0.0f, 0.0f, 0.0f, 0.0f);
    for (unsigned i = 0; i < stepCount_; ++i) {
        const Step& step = steps_[i];
        const TextureStage& stage = setup_.stages[step.stage];
        StageColors& result = *step.result;
        const CascadeRegisters registers{inputs_, step.current, &temp_};
        if (step.color.kind != Kind::General) {
            RunResolved(step.color, 0, 3, result);
        } else {
            RunGeneralOperation(stage.colorOp, stage.colorReads, stage.colorArgument, stage.colorBlendAlpha, stage,
                                step.stage, setup_, registers, 0, 3, result);
        }
        if (step.dotProduct) {
            // "replicate the sum to all color channels, including alpha"
            std::copy(result.r, result.r + kLanes, result.a);
        } else if (step.alpha.kind != Kind::General) {
            RunResolved(step.alpha, 3, 4, result);
        } else {
            RunGeneralOperation(stage.alphaOp, stage.alphaReads, stage.alphaArgument, stage.alphaBlendAlpha, stage,
                                step.stage, setup_, registers, 3, 4, result);
        }
        if (step.toTemp) temp_ = result;
    }
    return *output_;
}

void RunTextureStageCascade(const TextureStageSetup& setup, const TextureStageQuadInputs& inputs,
                            StageColors& color) {
    PreparedTextureStageCascade cascade(setup, inputs);
    color = cascade.Run();
}

const StageColors* SelectedStageSource(const TextureStageSetup& setup, const TextureStageQuadInputs& inputs,
                                       bool alpha) {
    // TEMP is (0, 0, 0, 0) before any stage writes it; CURRENT is diffuse at stage 0.
    static const StageColors zero = BroadcastStageColor(0.0f, 0.0f, 0.0f, 0.0f);
    const CascadeRegisters registers{inputs, inputs.diffuse, &zero};
    const TextureStage& stage = setup.stages[0];
    return alpha ? SourceColors(stage.alphaArgument[stage.alphaSelects], 0, registers)
                 : SourceColors(stage.colorArgument[stage.colorSelects], 0, registers);
}

void AddSpecularColor(const StageColors& specular, StageColors& color) {
    for (unsigned c = 0; c < 3; ++c) {
        const float* add = specular.Channel(c);
        float* channel = color.Channel(c);
        float sum[kLanes];  // local, so the loop vectorizes (no aliasing)
        for (unsigned i = 0; i < kLanes; ++i) sum[i] = std::clamp(channel[i] + add[i], 0.0f, 1.0f);
        std::copy(sum, sum + kLanes, channel);
    }
}

}  // namespace soft9
