#pragma once
// How a run, a study's variant or one of reproduce's tests ended: the one table of the
// status names summary.json, result.json, study.json and report.json write and read.
#include <string>

namespace porebox {

enum class RunStatus {
  completed,    // ran to its end
  unstable,     // stopped by a run guard (exit 3)
  interrupted,  // stopped by SIGINT or SIGTERM (exit 130 / 143)
  failed,       // an error stopped it (I/O, bad input found late, internal)
  diverged,     // a study variant whose numerical scheme diverged (a closed-form kind)
  missing,      // a study variant that wrote no result (--collect)
};

struct RunStatusName {
  RunStatus status;
  const char* name;
};
inline constexpr RunStatusName kRunStatuses[] = {
    {RunStatus::completed, "completed"}, {RunStatus::unstable, "unstable"}, {RunStatus::interrupted, "interrupted"},
    {RunStatus::failed, "failed"},       {RunStatus::diverged, "diverged"}, {RunStatus::missing, "missing"}};

inline const char* status_name(RunStatus s) {
  for (const RunStatusName& n : kRunStatuses)
    if (n.status == s) return n.name;
  return "?";
}

// Whether a status read from a file is `s` (a name of no status is none of them).
inline bool is_status(const std::string& name, RunStatus s) { return name == status_name(s); }

}  // namespace porebox
