#pragma once
#include <string>

#include "pixsrp/geometry/model_check.h"
#include "pixsrp/trace/srp_result.h"

namespace pixsrp {

/// `pixsrp force --json`: one JSON object with the keys of docs/commands.md (with partials, their
/// `partials` object, keyed by parameter).
std::string forceReportJson(const SrpResult& result);

/// `pixsrp force`: the same values as `key: value` lines and a per-component table.
std::string forceReportText(const SrpResult& result);

/// `pixsrp check`: the model summary and its warnings.
std::string checkReportText(const ModelSummary& summary);

}  // namespace pixsrp
