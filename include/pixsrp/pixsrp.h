#pragma once
// pixsrp: solar radiation pressure by pixel-array ray tracing (Ziebart 2004). The headers a user of
// the tracing library needs, in pipeline order; see docs/library.md and docs/architecture.md.
// pixsrp::eval (table lookup for orbit-determination codes, Eigen only) has its own headers under
// pixsrp/eval/ and is not included here.

// Geometry: the spacecraft file, its shapes and materials, the model checks.
#include "pixsrp/error.h"
#include "pixsrp/geometry/model_check.h"
#include "pixsrp/geometry/optical_parameters.h"
#include "pixsrp/geometry/spacecraft.h"
#include "pixsrp/geometry/spacecraft_loader.h"

// Trace: one Sun direction.
#include "pixsrp/trace/srp_model.h"
#include "pixsrp/trace/srp_result.h"
#include "pixsrp/sun.h"

// Sweep: many directions into tables, spin averages, the Fourier fit.
#include "pixsrp/sweep/fourier.h"
#include "pixsrp/sweep/spin.h"
#include "pixsrp/sweep/sweep.h"

// Tables: the writers of every format, the hit cloud.
#include "pixsrp/tables/hit_cloud.h"
#include "pixsrp/tables/table_csv.h"
#include "pixsrp/tables/table_formats.h"
