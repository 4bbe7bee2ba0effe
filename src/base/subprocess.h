#pragma once
// Running other programs: gnuplot for the plots, porebox itself for the tests of
// `reproduce` (one process per test, so tests share nothing and a crash stays in its test).
#include <string>
#include <vector>

namespace porebox {

// Whether `program` is an executable on PATH.
bool on_path(const std::string& program);

// Starts argv in directory `cwd` ("" = ours) with stdout and stderr appended to
// `log` ("" = inherited). Returns the child's pid; throws std::runtime_error.
int spawn(const std::vector<std::string>& argv, const std::string& cwd, const std::string& log);
// Waits for a child; returns its exit code (128 + signal if killed).
int wait_child(int pid);
// Waits for any child; returns its pid and sets `code`; -1 when none is left.
int wait_any(int& code);

// Path of porebox's executable, which reproduce and study start for their tests: the
// running one (/proc/self/exe) unless another was named (the Python module names the
// command line, since its own process is python3's).
std::string self_executable();
void set_self_executable(const std::string& path);

// `s` as one word for a POSIX shell: in single quotes, a quote inside as '\''.
std::string shell_quoted(const std::string& s);

}  // namespace porebox
