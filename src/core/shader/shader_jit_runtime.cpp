// The shader JIT's runtime (shader_jit.h): one LLVM ORC LLJIT instance for
// the process, made at the first compile, with the thunks
// (shader_jit_thunks.h) defined in it as absolute symbols; each program's
// module is added under its own resource tracker, so that the routine's
// code is freed with the routine (the ShaderProgram that holds it).
//
// The target machine is the host's, with two choices: FP operation fusion
// Strict (an fmul and an fadd never become an FMA: the interpreter rounds
// each), and no AVX-512 (valgrind, which the benchmarks' profiles run
// under, does not decode it; 16 lanes are two 256-bit registers anyway).
#include "core/shader/shader_jit_llvm.h"

#include "core/shader/shader_jit_thunks.h"

#include <llvm/ExecutionEngine/Orc/JITTargetMachineBuilder.h>
#include <llvm/ExecutionEngine/Orc/LLJIT.h>
#include <llvm/ExecutionEngine/Orc/ThreadSafeModule.h>
#include <llvm/Support/Error.h>
#include <llvm/Support/TargetSelect.h>

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <mutex>

namespace soft9 {
namespace {

namespace orc = llvm::orc;

// Compiles and frees run under this lock (compiles are rare: once per
// program).
std::mutex& JitMutex() {
    static std::mutex mutex;
    return mutex;
}

// The process's LLJIT, or null when LLVM cannot make one for this host.
// Never destroyed: programs may outlive static destruction order.
orc::LLJIT* Jit() {
    static orc::LLJIT* jit = []() -> orc::LLJIT* {
        llvm::InitializeNativeTarget();
        llvm::InitializeNativeTargetAsmPrinter();
        auto machine = orc::JITTargetMachineBuilder::detectHost();
        if (!machine) {
            llvm::consumeError(machine.takeError());
            return nullptr;
        }
        machine->getOptions().AllowFPOpFusion = llvm::FPOpFusion::Strict;
        machine->addFeatures({"-avx512f"});
        machine->setCodeGenOptLevel(llvm::CodeGenOpt::Default);
        auto built = orc::LLJITBuilder().setJITTargetMachineBuilder(std::move(*machine)).create();
        if (!built) {
            llvm::consumeError(built.takeError());
            return nullptr;
        }
        orc::LLJIT* j = built->release();
        orc::SymbolMap symbols;
        unsigned count = 0;
        const shader_jit::Thunk* thunks = shader_jit::Thunks(&count);
        for (unsigned i = 0; i < count; ++i) {
            symbols[j->mangleAndIntern(thunks[i].name)] = llvm::JITEvaluatedSymbol(
                llvm::pointerToJITTargetAddress(thunks[i].address), llvm::JITSymbolFlags::Exported);
        }
        if (auto error = j->getMainJITDylib().define(orc::absoluteSymbols(std::move(symbols)))) {
            llvm::consumeError(std::move(error));
            return nullptr;
        }
        return j;
    }();
    return jit;
}

class LlvmRoutine : public ShaderJitRoutine {
public:
    ~LlvmRoutine() override {
        if (!tracker) return;
        std::lock_guard<std::mutex> lock(JitMutex());
        llvm::consumeError(tracker->remove());
    }
    orc::ResourceTrackerSP tracker;
};

}  // namespace

std::unique_ptr<ShaderJitRoutine> CompileShaderJit(const ShaderProgramData& program) {
    if (!ShaderJitSupports(program)) return nullptr;
    std::lock_guard<std::mutex> lock(JitMutex());
    orc::LLJIT* jit = Jit();
    if (!jit) return nullptr;
    static std::atomic<unsigned> counter{0};
    const std::string name = "soft9_shader_" + std::to_string(counter++);
    auto context = std::make_unique<llvm::LLVMContext>();
    context->setOpaquePointers(true);
    auto routine = std::make_unique<LlvmRoutine>();
    std::string error;
    std::unique_ptr<llvm::Module> module =
        shader_jit::TranslateToLlvm(program, *context, name, &routine->constants, &error);
    if (!module) return nullptr;
    for (const ShaderJitConstant& c : routine->constants) {
        if (c.kind != ShaderJitConstant::Float) routine->floatRowsOnly = false;
        else routine->floatIndexEnd = std::max(routine->floatIndexEnd, unsigned(c.index) + 1);
    }
    module->setDataLayout(jit->getDataLayout());
    module->setTargetTriple(jit->getTargetTriple().str());
    orc::ResourceTrackerSP tracker = jit->getMainJITDylib().createResourceTracker();
    if (auto e = jit->addIRModule(tracker, orc::ThreadSafeModule(std::move(module), std::move(context)))) {
        llvm::consumeError(std::move(e));
        llvm::consumeError(tracker->remove());
        return nullptr;
    }
    auto address = jit->lookup(name);
    if (!address) {
        llvm::consumeError(address.takeError());
        llvm::consumeError(tracker->remove());
        return nullptr;
    }
    routine->tracker = tracker;
    routine->entry = address->toPtr<ShaderJitEntry>();
    return routine;
}

}  // namespace soft9
