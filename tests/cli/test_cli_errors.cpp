// Error-handling audit of the command line (issue 7): every user-facing error prints one
// line "nusselt <cmd>: error: ..." on stderr and exits 2; output files are never
// half-written (nothing is created on error, an existing file is left untouched, no
// temporary files are left behind). Each case is its own ctest test (CliError.Audit/<name>).
#include <algorithm>
#include <filesystem>
#include <fstream>
// GCC 12's <regex> under -O3 -fsanitize=address trips -Wmaybe-uninitialized inside
// libstdc++ (std::function in regex_automaton.h; a false positive of the header, not of
// this file): silenced for that header alone.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
#include <regex>
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic pop
#endif
#include <string>
#include <vector>

#include "cli_harness.h"

namespace {

namespace fs = std::filesystem;
using cli_test::CliRun;
using cli_test::run_cli;
using cli_test::ScratchDir;
using cli_test::slurp;

struct ErrorCase {
  const char* name;
  const char* args;
  const char* stderr_regex; // ECMAScript, searched in the one line of stderr
};

#define L " --alpha 0.3 --beta 0.2"
const ErrorCase kCases[] = {
    {"sample_no_map", "sample" L, "nusselt sample: error: --map is required"},
    {"sample_bad_map", "sample --map bogus" L, "nusselt sample: error: unknown map 'bogus'"},
    {"sample_bad_type", "sample --map cone --type half" L, "nusselt sample: error: --type"},
    {"sample_bad_pattern", "sample --map cone --pattern x" L, "unknown pattern 'x'"},
    {"sample_no_mode", "sample --map radial", "give exactly one of --alpha/--beta, --sphere"},
    {"sample_two_modes", "sample --map radial --sun 0,0,1,0.1 --normal 0,0,1" L,
     "give exactly one of"},
    {"sample_alpha_without_beta", "sample --map radial --alpha 0.1",
     "--alpha and --beta go together"},
    {"sample_world_no_normal", "sample --map radial --sphere 0,0,2,1 --point 0,0,0",
     "--normal is required"},
    {"sample_sphere_no_point", "sample --map radial --sphere 0,0,2,1 --normal 0,0,1",
     "--sphere needs --point"},
    {"sample_sphere_arity", "sample --map radial --sphere 0,0,2 --point 0,0,0 --normal 0,0,1",
     "--sphere: expected 4 comma-separated numbers, got '0,0,2'"},
    {"sample_sphere_unparsable",
     "sample --map radial --sphere a,b,c,d --point 0,0,0 --normal 0,0,1", "--sphere: cannot parse"},
    {"sample_sphere_radius", "sample --map radial --sphere 0,0,2,-1 --point 0,0,0 --normal 0,0,1",
     "radius must be positive"},
    {"sample_zero_normal", "sample --map radial --sphere 0,0,2,1 --point 0,0,0 --normal 0,0,0",
     "normal has zero length"},
    {"sample_inf_point", "sample --map radial --sphere 0,0,2,1 --point 0,0,inf --normal 0,0,1",
     "--point: value is NaN or infinite"},
    {"sample_sun_zero_dir", "sample --map radial --sun 0,0,0,0.1 --normal 0,0,1",
     "light direction has zero length"},
    {"sample_sun_angle", "sample --map radial --sun 0,0,1,2 --normal 0,0,1",
     "must be in \\[0, pi/2\\]"},
    {"sample_alpha_range", "sample --map cone --alpha 2 --beta 0",
     "alpha \\(cap half-angle\\) must be in \\[0, pi/2\\]"},
    {"sample_beta_range", "sample --map cone --alpha 0.1 --beta -2",
     "beta \\(elevation of the cap centre\\) must be in"},
    {"sample_alpha_nan", "sample --map cone --alpha nan --beta 0", "NaN or infinite"},
    {"sample_count_text", "sample --map cone --count abc" L, "--count"},
    // A negative count must be a usage error naming --count, not a wrapped-around reserve().
    {"sample_count_negative", "sample --map cone --count -5" L, "--count"},
    {"sample_unknown_option", "sample --map cone --bogus" L, "not expected: --bogus"},
    {"cap_missing", "cap", "nusselt cap: error: --alpha is required"},
    {"cap_alpha_range", "cap --alpha 2 --beta 0",
     "nusselt cap: error: alpha \\(cap half-angle\\) must be in"},
    {"cap_beta_range", "cap --alpha 0.1 --beta 3", "nusselt cap: error: beta"},
    {"cap_type", "cap --alpha 0.1 --beta 0 --type x", "nusselt cap: error: --type"},
    {"cap_unparsable", "cap --alpha x --beta 0", "nusselt cap: error: .*--alpha"},
    {"cap_extra", "cap --alpha 0.1 --beta 0 extra", "nusselt cap: error: .*extra"},
    {"main_unknown_command", "bogus", "nusselt: error: unknown command 'bogus'"},
    {"main_unknown_option", "--bogus", "nusselt: error: unknown option '--bogus'"},
    {"selftest_samples", "selftest --samples 0", "nusselt selftest: error: --samples"},
    {"selftest_threads", "selftest --threads 5000", "nusselt selftest: error: --threads"},
};

// Exit code 2 and exactly one line on stderr that matches `regex`.
void expect_usage_error(const CliRun& r, const std::string& args, const std::string& regex) {
  EXPECT_EQ(r.code, 2) << "nusselt " << args << "\nstderr: " << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1)
      << "nusselt " << args << "\nstderr: " << r.err;
  EXPECT_TRUE(std::regex_search(r.err, std::regex(regex)))
      << "nusselt " << args << "\nstderr does not match /" << regex << "/: " << r.err;
}

// No temporary files (*.tmp*) left in `dir`.
void expect_no_leftovers(const fs::path& dir) {
  for (const auto& e : fs::directory_iterator(dir))
    EXPECT_EQ(e.path().filename().string().find(".tmp"), std::string::npos)
        << "temporary file left behind: " << e.path();
}

class CliError : public testing::TestWithParam<ErrorCase> {};

TEST_P(CliError, Audit) {
  const ErrorCase& c = GetParam();
  expect_usage_error(run_cli(c.args), c.args, c.stderr_regex);
}

INSTANTIATE_TEST_SUITE_P(Cases, CliError, testing::ValuesIn(kCases),
                         [](const testing::TestParamInfo<ErrorCase>& i) { return i.param.name; });

TEST(CliFiles, BadExtensionCreatesNothing) {
  ScratchDir d;
  expect_usage_error(run_cli("sample --map cone -o x.txt" L, d.path.string()), "-o x.txt",
                     "-o: output must end in .csv or .npy, got 'x.txt'");
  EXPECT_FALSE(fs::exists(d.path / "x.txt"));
}

TEST(CliFiles, MissingFolderIsNotCreated) {
  ScratchDir d;
  expect_usage_error(run_cli("sample --map cone -o nodir/x.csv" L, d.path.string()),
                     "-o nodir/x.csv", "cannot write 'nodir/x.csv'");
  EXPECT_FALSE(fs::exists(d.path / "nodir"));
}

TEST(CliFiles, OutputThatIsAFolder) {
  ScratchDir d;
  fs::create_directory(d.path / "d.csv");
  expect_usage_error(run_cli("sample --map cone -o d.csv" L, d.path.string()), "-o d.csv", "d.csv");
  expect_no_leftovers(d.path);
}

TEST(CliFiles, ExistingFileUntouchedOnError) {
  ScratchDir d;
  std::ofstream(d.file("keep.csv")) << "KEEP\n";
  expect_usage_error(run_cli("sample --map cone --alpha 3 --beta 0 -o keep.csv", d.path.string()),
                     "--alpha 3", "alpha \\(cap half-angle\\)");
  EXPECT_EQ(slurp(d.file("keep.csv")), "KEEP\n");
  expect_usage_error(run_cli("sample --map nope -o keep.csv" L, d.path.string()), "--map nope",
                     "unknown map");
  EXPECT_EQ(slurp(d.file("keep.csv")), "KEEP\n");
  std::ofstream(d.file("keep.npy")) << "KEEP\n";
  expect_usage_error(
      run_cli("sample --map radial --sun 0,0,1,0.1 --normal 0,0,0 -o keep.npy", d.path.string()),
      "--normal 0,0,0", "normal has zero length");
  EXPECT_EQ(slurp(d.file("keep.npy")), "KEEP\n");
  expect_no_leftovers(d.path);
}

TEST(CliFiles, WriteReplacesTheFile) {
  ScratchDir d;
  std::ofstream(d.file("ok.csv")) << "OLD\n";
  CliRun r = run_cli("sample --map radial --count 100 -o ok.csv" L, d.path.string());
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string csv = slurp(d.file("ok.csv"));
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 101);
  r = run_cli("sample --map radial --count 100 -o ok.npy" L, d.path.string());
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(slurp(d.file("ok.npy")).substr(1, 5), "NUMPY");
  expect_no_leftovers(d.path);
}

TEST(CliMain, NoCommandPrintsUsageAndExits2) {
  const CliRun r = run_cli("");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("usage: nusselt <command>"), std::string::npos) << r.err;
  EXPECT_TRUE(r.out.empty());
}

TEST(CliMain, HelpAndVersion) {
  CliRun r = run_cli("--help");
  EXPECT_EQ(r.code, 0);
  for (const char* cmd : {"report", "render", "sample", "cap", "plot-map", "selftest"})
    EXPECT_NE(r.out.find(std::string("  ") + cmd + " "), std::string::npos) << cmd << r.out;
  EXPECT_EQ(run_cli("help").out, r.out);
  r = run_cli("--version");
  EXPECT_EQ(r.code, 0);
  EXPECT_TRUE(std::regex_match(r.out, std::regex("nusselt [0-9]+\\.[0-9]+\\.[0-9]+\n"))) << r.out;
  // a command's --help is the command's own
  r = run_cli("selftest --help");
  EXPECT_EQ(r.code, 0);
  EXPECT_NE(r.out.find("--samples"), std::string::npos) << r.out;
}
#undef L

} // namespace
