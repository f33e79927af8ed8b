// RunInChildProcess: the result travels back through a pipe.
#include "demo_run.h"

#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdint>
#include <cstring>

namespace imgui_client {
namespace {

class Writer {
public:
    explicit Writer(int fd) : fd_(fd) {}
    void Bytes(const void* data, size_t size) {
        const char* p = static_cast<const char*>(data);
        while (size > 0) {
            const ssize_t n = write(fd_, p, size);
            if (n <= 0) return;
            p += n;
            size -= size_t(n);
        }
    }
    void U64(uint64_t v) { Bytes(&v, sizeof(v)); }
    void F64(double v) { Bytes(&v, sizeof(v)); }
    void Str(const std::string& s) {
        U64(s.size());
        Bytes(s.data(), s.size());
    }

private:
    int fd_;
};

class Reader {
public:
    explicit Reader(int fd) : fd_(fd) {}
    bool Bytes(void* data, size_t size) {
        char* p = static_cast<char*>(data);
        while (size > 0) {
            const ssize_t n = read(fd_, p, size);
            if (n <= 0) return ok_ = false;
            p += n;
            size -= size_t(n);
        }
        return ok_;
    }
    uint64_t U64() {
        uint64_t v = 0;
        Bytes(&v, sizeof(v));
        return v;
    }
    double F64() {
        double v = 0;
        Bytes(&v, sizeof(v));
        return v;
    }
    std::string Str() {
        const uint64_t size = U64();
        if (!ok_ || size > (1u << 20)) return ok_ = false, std::string();
        std::string s(size, '\0');
        Bytes(s.data(), size);
        return s;
    }
    bool ok() const { return ok_; }

private:
    int fd_;
    bool ok_ = true;
};

void Send(Writer& out, const RunResult& result) {
    out.Str(result.error);
    out.Str(result.renderer);
    out.F64(result.renderMsPerFrame);
    out.F64(result.imguiMsPerFrame);
    out.Str(result.scriptCheck);
    out.U64(uint64_t(int64_t(result.resetFrame)));
    out.U64(result.notes.size());
    for (const std::string& note : result.notes) out.Str(note);
    out.U64(result.captures.size());
    for (const Image& image : result.captures) {
        out.U64(uint64_t(image.width));
        out.U64(uint64_t(image.height));
        out.Bytes(image.rgb.data(), image.rgb.size());
    }
}

RunResult Receive(Reader& in) {
    RunResult result;
    result.error = in.Str();
    result.renderer = in.Str();
    result.renderMsPerFrame = in.F64();
    result.imguiMsPerFrame = in.F64();
    result.scriptCheck = in.Str();
    result.resetFrame = int(int64_t(in.U64()));
    const uint64_t notes = in.U64();
    for (uint64_t i = 0; in.ok() && i < notes && i < 64; ++i) result.notes.push_back(in.Str());
    const uint64_t captures = in.U64();
    for (uint64_t i = 0; in.ok() && i < captures && i < 16; ++i) {
        Image image;
        image.width = int(in.U64());
        image.height = int(in.U64());
        if (!in.ok() || image.width <= 0 || image.height <= 0 || image.width > 8192 || image.height > 8192) break;
        image.rgb.resize(size_t(image.width) * image.height * 3);
        in.Bytes(image.rgb.data(), image.rgb.size());
        result.captures.push_back(std::move(image));
    }
    if (!in.ok()) result.error = "the child process's result was cut short";
    return result;
}

RunResult Failure(const char* why) {
    RunResult result;
    result.error = why;
    return result;
}

}  // namespace

RunResult RunInChildProcess(const std::function<RunResult()>& run) {
    int fds[2];
    if (pipe(fds) != 0) return Failure("pipe failed");
    const pid_t child = fork();
    if (child < 0) return Failure("fork failed");
    if (child == 0) {
        close(fds[0]);
        const RunResult result = run();
        Writer out(fds[1]);
        Send(out, result);
        close(fds[1]);
        _exit(0);
    }
    close(fds[1]);
    Reader in(fds[0]);
    RunResult result = Receive(in);
    close(fds[0]);
    int status = 0;
    waitpid(child, &status, 0);
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
        result.error = WIFSIGNALED(status) ? "the child process died of signal " + std::to_string(WTERMSIG(status))
                                           : "the child process failed";
    }
    return result;
}

double NowMs() {
    using namespace std::chrono;
    return duration<double, std::milli>(steady_clock::now().time_since_epoch()).count();
}

}  // namespace imgui_client
