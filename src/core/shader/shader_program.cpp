// BuildShaderProgram / InterfaceOf / RunShader: the engine's entry points
// (shader_program.h) over the translated program (shader_ir.h), the
// interpreter (shader_interpreter.cpp) and the JIT (shader_jit.h), whose
// routine is compiled at the first run of a program it takes and kept with
// the program.
#include "core/shader/shader_program.h"

#include "core/shader/shader_ir.h"
#include "core/shader/shader_jit.h"

#include <atomic>
#include <mutex>

namespace soft9 {

class ShaderProgram {
public:
    ShaderProgramData data;
    // The JIT routine, compiled once (workers may run the program at once);
    // null: the interpreter runs the program. It depends on the program
    // alone (sampling goes through the bound samplers' routines at run
    // time), so no draw state keys it.
    // (An acquire load per batch rather than std::call_once, which sets
    // thread_locals on every call in libstdc++.)
    mutable std::atomic<bool> jitDone{false};
    mutable std::mutex jitMutex;
    mutable std::unique_ptr<ShaderJitRoutine> jit;

    const ShaderJitRoutine* Jit() const {
        if (!jitDone.load(std::memory_order_acquire)) {
            std::lock_guard<std::mutex> lock(jitMutex);
            if (!jitDone.load(std::memory_order_relaxed)) {
                jit = CompileShaderJit(data);
                jitDone.store(true, std::memory_order_release);
            }
        }
        return jit.get();
    }
};

std::shared_ptr<const ShaderProgram> BuildShaderProgram(const ParsedShader& shader, std::string* error) {
    auto program = std::make_shared<ShaderProgram>();
    std::string message;
    if (!TranslateShader(shader, &program->data, &message)) {
        if (error) *error = message.empty() ? "the shader engine cannot run this program" : message;
        return nullptr;
    }
    return program;
}

const ShaderInterface& InterfaceOf(const ShaderProgram& program) { return program.data.io; }

void RunShader(const ShaderProgram& program, const ShaderConstants& constants, const SamplerSetup* const* samplers,
               ShaderBatch* batch) {
    if (!batch) return;
    if (ShaderJitEnabled()) {
        if (const ShaderJitRoutine* routine = program.Jit()) {
            if (RunShaderJit(*routine, program.data, constants, samplers, batch)) return;
        }
    }
    RunShaderProgram(program.data, constants, samplers, batch);
}

void RunShaderInterpreted(const ShaderProgram& program, const ShaderConstants& constants,
                          const SamplerSetup* const* samplers, ShaderBatch* batch) {
    if (batch) RunShaderProgram(program.data, constants, samplers, batch);
}

bool RunShaderJitted(const ShaderProgram& program, const ShaderConstants& constants,
                     const SamplerSetup* const* samplers, ShaderBatch* batch) {
    if (!batch || !ShaderJitBuiltIn()) return false;
    const ShaderJitRoutine* routine = program.Jit();
    return routine && RunShaderJit(*routine, program.data, constants, samplers, batch);
}

}  // namespace soft9
