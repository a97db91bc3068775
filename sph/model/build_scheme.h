#pragma once
// Builds, from 2.dat, the scheme and the terms a scene needs (DESIGN: model/). Only the
// terms of the chosen mode are constructed: a water scene gets no constitutive law and no
// stress arrays, a solid scene no pressure solve.
#include <memory>

#include "sph/config/parameters.h"
#include "sph/schemes/scheme.h"

namespace sph::model {

template <int D = 2>
std::unique_ptr<schemes::SchemeOf<D>> build_scheme(const Parameters& p);

}  // namespace sph::model
