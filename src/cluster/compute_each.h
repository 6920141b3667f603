#pragma once
// How a sweep's tracing threads share out directions (internal: direction_run.cpp and
// SrpModel::computeAll).
#include <cstddef>
#include <functional>
#include <optional>
#include <utility>
#include <vector>

#include "pixsrp/trace/srp_model.h"

namespace pixsrp::detail {

/// Throws std::invalid_argument for a Sun or articulation Sun that is not a finite unit vector, or
/// settings out of range: what SrpModel::compute checks before it traces.
void validateTrace(const Vec3& sun_B, const Vec3& articulationSun_B, const TraceSettings& settings);

/// Every direction is checked first (validateTrace), so that a bad one fails every rank and
/// thread at once rather than whichever is handed it. Then it traces the directions that `next()`
/// hands out until it returns none: with `wholeDirections` each of `execution.threads` threads
/// traces whole directions (SrpModel::compute on one thread, each call on a scene of its own),
/// otherwise every thread traces each one in turn.
/// `done(index, result)` follows each, one call at a time, with a null result for a direction
/// given up on `execution.cancel`. `next()` may wait for work; it is called one call at a time.
/// The first exception of a trace stops the handing out and is rethrown at the end; `failed()`
/// is called at once then, so that a `next()` that waits can be woken (to return none).
void computeEach(const SrpModel& model, const std::vector<std::pair<Vec3, Vec3>>& directions, const TraceSettings& settings,
                 const TraceExecution& execution, const std::function<std::optional<std::size_t>()>& next,
                 const std::function<void(std::size_t index, const SrpResult* result)>& done, bool wholeDirections,
                 const std::function<void()>& failed = {});

}  // namespace pixsrp::detail
