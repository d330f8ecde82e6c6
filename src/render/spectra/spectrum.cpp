// Spectra -> linear sRGB as in Mitsuba 3's RGB variants (core/spectrum.cpp, the XML parser's
// create_texture_from_spectrum): the definitions are Mitsuba's, the code is ours.
#include "spectrum.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <sstream>

namespace nusselt::render::spectra {
namespace {

// Linear interpolation of a table on the CIE grid; 0 outside [360, 830].
double cie_lerp(const double* table, double lambda) {
  if (!(lambda >= kCieMin && lambda <= kCieMax)) return 0;
  const double t = (lambda - kCieMin) * ((kCieSamples - 1) / (kCieMax - kCieMin));
  const int i = std::min(int(t), kCieSamples - 2);
  const double w = t - i;
  return (1 - w) * table[i] + w * table[i + 1];
}

bool parse_number(const std::string& s, double* v) {
  const char* b = s.c_str();
  char* end = nullptr;
  *v = std::strtod(b, &end);
  return end != b && *end == '\0' && std::isfinite(*v);
}

} // namespace

V3 cie_xyz(double lambda) {
  return {cie_lerp(kCieX, lambda), cie_lerp(kCieY, lambda), cie_lerp(kCieZ, lambda)};
}

double cie_d65(double lambda) {
  return cie_lerp(kD65, lambda) * kD65Normalization;
}

V3 xyz_to_srgb(V3 c) {
  return {3.240479 * c.x - 1.537150 * c.y - 0.498535 * c.z,
          -0.969256 * c.x + 1.875991 * c.y + 0.041556 * c.z,
          0.055648 * c.x - 0.204043 * c.y + 1.057311 * c.z};
}

V3 tabulated_to_srgb(const Tabulated& s, Role role, bool* clamped) {
  const bool d65 = role != Role::emission;
  V3 xyz(0);
  const int steps = 1000;
  const std::vector<double>& wl = s.wavelengths;
  for (int i = 0; i < steps; ++i) {
    const double w = kCieMin + (i / double(steps - 1)) * (kCieMax - kCieMin);
    if (w < wl.front() || w > wl.back()) continue;
    // The interval [wl[k], wl[k+1]] holding w (the last one for w == wl.back()).
    size_t k = size_t(std::upper_bound(wl.begin(), wl.end(), w) - wl.begin());
    k = std::min(std::max<size_t>(k, 1), wl.size() - 1) - 1;
    const double w0 = wl[k], w1 = wl[k + 1];
    const double v = ((w - w1) * s.values[k] + (w0 - w) * s.values[k + 1]) / (w0 - w1);
    xyz += cie_xyz(w) * (v * kCieYNormalization * (d65 ? cie_d65(w) : 1.0));
  }
  xyz *= (kCieMax - kCieMin) / steps;
  const V3 rgb = xyz_to_srgb(xyz);
  if (!finite(rgb)) return rgb; // overflow: the caller reports it
  const V3 lo = vmax(rgb, V3(0));
  const V3 out = role == Role::reflectance ? vmin(lo, V3(1)) : lo;
  if (clamped) *clamped = out.x != rgb.x || out.y != rgb.y || out.z != rgb.z;
  return out;
}

V3 uniform_to_srgb(double value, Role role) {
  return role == Role::emission ? value * xyz_to_srgb(V3(1)) : V3(value);
}

double planck(double lambda_nm, double kelvin) {
  const double c = 2.99792458e8, h = 6.62607004e-34, k = 1.38064852e-23; // Mitsuba's
  const double l = lambda_nm * 1e-9;
  // per metre of wavelength -> per nanometre (1e-9)
  return 1e-9 * 2 * h * c * c / (std::pow(l, 5) * std::expm1(h * c / (k * l * kelvin)));
}

V3 blackbody_srgb(double kelvin) {
  Tabulated s;
  for (int w = int(kCieMin); w <= int(kCieMax); ++w) {
    s.wavelengths.push_back(w);
    s.values.push_back(planck(w, kelvin));
  }
  return tabulated_to_srgb(s, Role::emission);
}

bool parse_pairs(const std::string& text, Tabulated* out, std::string* error) {
  std::string norm = text;
  std::replace(norm.begin(), norm.end(), ',', ' ');
  std::istringstream in(norm);
  std::string tok;
  while (in >> tok) {
    const size_t c = tok.find(':');
    double w, v;
    if (c == std::string::npos || !parse_number(tok.substr(0, c), &w) ||
        !parse_number(tok.substr(c + 1), &v)) {
      *error = "invalid spectrum entry '" + tok + "' (expected wavelength:value pairs)";
      return false;
    }
    out->wavelengths.push_back(w);
    out->values.push_back(v);
  }
  return check(*out, error);
}

bool parse_spd(const std::string& text, Tabulated* out, std::string* error) {
  std::istringstream in(text);
  std::string line;
  for (int n = 1; std::getline(in, line); ++n) {
    const size_t hash = line.find('#');
    if (hash != std::string::npos) line.resize(hash);
    std::istringstream ls(line);
    std::vector<std::string> toks;
    for (std::string t; ls >> t;) toks.push_back(t);
    if (toks.empty()) continue;
    double w, v;
    if (toks.size() != 2 || !parse_number(toks[0], &w) || !parse_number(toks[1], &v)) {
      *error = "line " + std::to_string(n) + ": expected 'wavelength value'";
      return false;
    }
    out->wavelengths.push_back(w);
    out->values.push_back(v);
  }
  return check(*out, error);
}

bool check(const Tabulated& s, std::string* error) {
  if (s.wavelengths.size() < 2) {
    *error = "a spectrum needs at least two wavelength:value pairs";
    return false;
  }
  for (size_t i = 1; i < s.wavelengths.size(); ++i)
    if (!(s.wavelengths[i] > s.wavelengths[i - 1])) {
      *error = "wavelengths must increase";
      return false;
    }
  return true;
}

} // namespace nusselt::render::spectra
