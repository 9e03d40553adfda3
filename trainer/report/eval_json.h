#pragma once
// The eval file of `vpf eval --json OUT.json`:
//   {"policy": "...", "path": "test", "workbench": "",
//    "runs": [{"direction": "+x", "mean_error_mm": 1.2, "duration_s": 31.7,
//              "completed": true, "energy_j": 812.5, "seed": 1, "steps": 990,
//              "end_reason": "path_complete"}, ...],
//    "summary": {"error_mm": {"n", "mean", "sd", "min", "max", "median", "iqr"},
//                "duration_s": {...}, "energy_j": {...}, "completion_rate": 1}}
// Undefined statistics (an SD of one value, anything of no value) are written as null.
// The summary is derived from the runs: the reader checks its shape but recomputes it
// from the runs, so a hand-edited summary cannot disagree with the data.

#include <string>

#include "pipeline/json.h"
#include "trainer/report/eval_result.h"

namespace vpf::report {

Json to_json(const EvalResult& result);
// `source` names the file in errors: "FILE: runs[2]: missing \"completed\"".
EvalResult eval_result_from_json(const Json& document, const std::string& source);

// Throws JsonError naming the file when it cannot be written, read or understood.
void write_eval_json(const EvalResult& result, const std::string& file);
EvalResult read_eval_json(const std::string& file);

}  // namespace vpf::report
