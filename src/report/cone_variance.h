// "Where the method pays", from exact numbers: the relative variance of one cone sample's
// estimate of an unoccluded diffuse point's irradiance from a spherical cap of angular
// radius alpha whose centre is at elevation beta above the tangent plane. A cone sample w
// (uniform in the cap's solid angle) estimates E = L |cap| cos+(w); its relative variance
// is E[c^2] / E[c]^2 - 1 with c = max(0, n.w). Projected-solid-angle sampling draws w with
// density proportional to cos+(w): its estimate is constant, its variance exactly 0.
#pragma once
#include <vector>

namespace nusselt::report {

// E[c] and E[c^2] over the cap (uniform in solid angle), by quadrature: the azimuthal
// integral of a clipped cosine in closed form, the polar one by Gauss-Kronrod.
struct ConeMoments {
  double mean = 0, mean_square = 0;
};
ConeMoments cone_moments(double alpha, double beta);

// E[c^2] / E[c]^2 - 1; negative (-1) where the cap is wholly below the horizon
// (beta <= -alpha: no irradiance) or the arguments are out of range.
double cone_relative_variance(double alpha, double beta);

// The same over a grid: values[i * betas.size() + j] for alphas[i], betas[j].
std::vector<double> cone_relative_variance_grid(const std::vector<double>& alphas,
                                                const std::vector<double>& betas);

} // namespace nusselt::report
