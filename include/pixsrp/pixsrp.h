#pragma once
// pixsrp: solar radiation pressure by pixel-array ray tracing (Ziebart 2004). The headers a user of
// the tracing library needs, in pipeline order; see docs/library.md and docs/architecture.md.
// pixsrp::eval (table lookup for orbit-determination codes, Eigen only) has its own headers under
// pixsrp/eval/ and is not included here.

// Geometry: the spacecraft file, its shapes and materials, the model checks.
#include "pixsrp/error.h"
#include "pixsrp/model_check.h"
#include "pixsrp/spacecraft.h"
#include "pixsrp/spacecraft_loader.h"

// Trace: one Sun direction.
#include "pixsrp/srp_model.h"
#include "pixsrp/srp_result.h"
#include "pixsrp/sun.h"

// Sweep: many directions into tables, spin averages, the Fourier fit.
#include "pixsrp/fourier.h"
#include "pixsrp/spin.h"
#include "pixsrp/sweep.h"

// Tables: the writers of every format, the hit cloud.
#include "pixsrp/hit_cloud.h"
#include "pixsrp/table_csv.h"
#include "pixsrp/table_formats.h"
