// Runs a shell command line for a test (popen: a tool's stdout, with whatever redirection the
// line carries) and returns its exit status; -1 when it could not run or did not exit normally.
#pragma once

#include <sys/wait.h>

#include <cstdio>
#include <string>

namespace kestrel::testing {

inline int runCommand(const std::string& command, std::string* out) {
    FILE* p = ::popen(command.c_str(), "r");
    if (!p) return -1;
    char buf[4096];
    std::size_t n;
    while ((n = std::fread(buf, 1, sizeof buf, p)) > 0)
        out->append(buf, n);
    const int status = ::pclose(p);
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

}  // namespace kestrel::testing
