// Spectra in an RGB renderer, converted to linear sRGB at load time as Mitsuba 3's RGB
// variants do (internal). Tabulated spectra (wavelength:value pairs, .spd files) are
// integrated against the CIE 1931 matching functions and converted XYZ -> linear sRGB:
// reflectances weighted by the normalised D65 illuminant (so that a constant 1 is white),
// emitters not (a constant 1 is Mitsuba's purple-ish equal-energy white).
#pragma once
#include <string>
#include <vector>

#include "geom.h"

namespace nusselt::render::spectra {

constexpr int kCieSamples = 95; // 360-830 nm every 5 nm
constexpr double kCieMin = 360, kCieMax = 830;
extern const double kCieX[kCieSamples], kCieY[kCieSamples], kCieZ[kCieSamples];
extern const double kD65[kCieSamples];
// Mitsuba's scale factors: a unit spectrum integrates to luminance 1 under them.
constexpr double kCieYNormalization = 1 / 106.7502593994140625;
constexpr double kD65Normalization = 1 / 98.99741751876255;

struct Tabulated {
  std::vector<double> wavelengths; // nm, increasing
  std::vector<double> values;
};

// How a spectrum is used: Mitsuba converts by the parameter's role.
enum class Role {
  reflectance, // bounded to [0, 1], weighted by D65
  emission,    // inside an <emitter>: not weighted, clamped at 0 only
  unbounded    // eta, k, int_ior, ext_ior, sigma_t: D65-weighted, clamped at 0 only
};

V3 cie_xyz(double lambda);     // the matching functions, linear between the 5 nm nodes
double cie_d65(double lambda); // D65 scaled by kD65Normalization
V3 xyz_to_srgb(V3 xyz);        // ITU-R BT.709 primaries, D65 white (Mitsuba's matrix)

// Mitsuba's spectrum_list_to_srgb: the spectrum (linear between its nodes, zero outside)
// times the CMFs (and D65) summed at 1000 points over [360, 830] nm, then XYZ -> sRGB and
// clamped. *clamped (optional) tells whether the colour was out of gamut. Not finite if the
// values overflow.
V3 tabulated_to_srgb(const Tabulated& s, Role role, bool* clamped = nullptr);

// A single value: Mitsuba's uniform spectrum (inside an emitter, value * xyz_to_srgb(1)).
V3 uniform_to_srgb(double value, Role role);

// Planck's law in W m^-2 sr^-1 nm^-1 at lambda (nm), temperature (K).
double planck(double lambda_nm, double kelvin);
// A blackbody emitter spectrum as Mitsuba's spectral variants render it (Mitsuba's RGB
// variants reject blackbody): Planck's law tabulated at 1 nm over [360, 830] as an
// emission spectrum.
V3 blackbody_srgb(double kelvin);

// Parses "400:0.5, 500:0.7" (Mitsuba's wavelength:value pairs); false with *error set.
bool parse_pairs(const std::string& text, Tabulated* out, std::string* error);
// Parses a .spd file's text: "wavelength value" per line, '#' comments; false with *error.
bool parse_spd(const std::string& text, Tabulated* out, std::string* error);
// At least two nodes, increasing wavelengths, finite values; false with *error.
bool check(const Tabulated& s, std::string* error);

} // namespace nusselt::render::spectra
