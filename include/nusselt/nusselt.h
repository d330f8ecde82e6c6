// Nusselt: sampling spherical lights by projected solid angle (Urena & Georgiev, EGSR 2018).
// Header-only, standard library only, host and CUDA device code. Start with ProjectedCap.
#pragma once
#include "cap_geometry.h"
#include "cap_setup.h"
#include "cone.h"
#include "config.h"
#include "hybrid_map.h"
#include "map.h"
#include "parallel_map.h"
#include "projected_cap.h"
#include "radial_map.h"
#include "vec.h"
