// The shader JIT (issue 9 point 3): straight-line shader programs (ps_2_0+,
// vs_1_1+, a0 and c[a0.x + n] included) compiled by LLVM (ORC LLJIT) into one native routine per program
// that does what RunShaderProgram / Interpreter::Run do over one batch, bit
// for bit. The interpreter stays the reference and the fallback: programs
// the JIT does not take (flow control, predication, relative addressing,
// aL, ps_1_x, texldd) and builds without LLVM run there.
//
// The pieces: shader_jit_compiler.cpp (the IR to LLVM IR translation),
// shader_jit_runtime.cpp (the LLJIT instance, compiling and freeing
// routines, running one), shader_jit_thunks.cpp (the C++ functions the
// routines call: sampling and the library maths). Internal to the engine.
#pragma once

#include "core/shader/shader_ir.h"

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace soft9 {

// What a routine reads and writes, filled per batch by RunShaderJit. The
// routine reads fields at their offsetof, so this is a plain C struct.
struct ShaderJitArgs {
    const LaneVec4* inputs;    // ShaderBatch::inputs
    const float* position;     // ShaderBatch::position, [2][16]
    const float* face;         // ShaderBatch::face
    float* depth;              // ShaderBatch::depth: in, and out when the program writes oDepth
    LaneVec4* color;           // ShaderBatch::color, [4]
    LaneVec4* outputs;         // ShaderBatch::outputs (vertex shaders)
    const float* constants;    // the constant table, [row][4] (ShaderJitRoutine::constants)
    const SamplerSetup* const* samplers;
    uint32_t exec;    // the lanes that run (ShaderBatch::laneMask)
    uint32_t killed;  // out: the lanes texkill discarded (of exec)
    uint32_t samplerCount;  // 16 for pixel shaders, 4 for vertex shaders (D3DVERTEXTEXTURESAMPLER0-3)
    // For the relative constant reads (c[a0.x + n]) of the relative thunk.
    const ShaderProgramData* program;
    const ShaderConstants* constantFile;
};

using ShaderJitEntry = void (*)(ShaderJitArgs*);

// A constant the routine reads from the table, row by row: float constants
// the program does not def (SetPixelShaderConstantF), i# and b# registers.
struct ShaderJitConstant {
    enum Kind : uint8_t { Float, Int, Bool } kind = Float;
    uint16_t index = 0;
};

// One compiled program: its entry point and the code's lifetime (freed with
// the routine).
class ShaderJitRoutine {
public:
    virtual ~ShaderJitRoutine() = default;
    ShaderJitEntry entry = nullptr;
    std::vector<ShaderJitConstant> constants;
    // Of `constants`: whether every row is a float constant, and one past
    // the highest index. Float rows only: the routine reads c[n] at row n
    // of the table (not at its row in `constants`), so a file that holds
    // floatIndexEnd rows is the table itself (RunShaderJit's common case:
    // nothing copied per batch).
    bool floatRowsOnly = true;
    unsigned floatIndexEnd = 0;
};

// Whether this build has the JIT (LLVM 15 found, SOFT9_SHADER_JIT on).
bool ShaderJitBuiltIn();

// Whether the JIT is built in and not turned off (SOFT9_SHADER_JIT=0 in the
// environment, read once).
bool ShaderJitEnabled();

// Whether the JIT can compile the program; *why says what it cannot when
// it cannot.
bool ShaderJitSupports(const ShaderProgramData& program, std::string* why = nullptr);

// The routine for the program, or null (not supported, the JIT not built,
// a compile error): the caller runs the interpreter. Thread-safe.
std::unique_ptr<ShaderJitRoutine> CompileShaderJit(const ShaderProgramData& program);

// Runs one batch through the routine; false (nothing run) where the batch
// is one the routine does not take (no inputs; a vertex batch without
// outputs).
bool RunShaderJit(const ShaderJitRoutine& routine, const ShaderProgramData& program,
                  const ShaderConstants& constants, const SamplerSetup* const* samplers, ShaderBatch* batch);

// The two paths of RunShader (shader_program.cpp) on their own, for the
// tests that compare them: the interpreter; the JIT's routine (false,
// nothing run, where the JIT does not take the program or is not built;
// the environment is not read).
void RunShaderInterpreted(const ShaderProgram& program, const ShaderConstants& constants,
                          const SamplerSetup* const* samplers, ShaderBatch* batch);
bool RunShaderJitted(const ShaderProgram& program, const ShaderConstants& constants,
                     const SamplerSetup* const* samplers, ShaderBatch* batch);

}  // namespace soft9
