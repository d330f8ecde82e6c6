// nusselt render: render a Mitsuba 3 XML scene (or the built-in default scene).
#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include <unistd.h>

#include <nlohmann/json.hpp>
#include <parser_info.h>
#include <render.h>

#include "cli_util.h"
#include "commands.h"

int cmd_render(int argc, char** argv) {
  namespace nr = nusselt::render;
  CLI::App app("Render a Mitsuba 3 XML scene (a subset: see docs/renderer.md) with direct or path "
               "tracing; sphere and sun lights are sampled by projected solid angle. Without "
               "SCENE, renders the built-in default scene.",
               "render");
  std::string scene_path, out = "render.exr", light = "radial", sampler, selection;
  std::vector<std::string> defines;
  int spp = 0, threads = 0, width = 0, height = 0;
  uint64_t seed = 0;
  bool quiet = false, print_scene = false, pixel_center = false;
  app.add_option("scene", scene_path, "scene file (Mitsuba 3 XML); default: the built-in scene");
  app.add_option("-o,--output", out, "output image: .exr (linear float), .pfm or .png (sRGB)")
      ->capture_default_str();
  app.add_option("--spp", spp, "samples per pixel (default: the scene's sample_count)")
      ->check(CLI::Range(1, 1 << 24));
  auto* ls_opt =
      app.add_option("--light-sampling", light,
                     "sphere/sun light sampling: cone (uniform solid angle), parallel, "
                     "radial or hybrid (projected solid angle; hybrid: radial, and parallel "
                     "on lunes); default: the scene's integrator 'light_sampling' string, "
                     "else radial")
          ->check(CLI::IsMember({"cone", "parallel", "radial", "hybrid"}));
  app.add_option("--light-selection", selection,
                 "how lights are chosen per emitter sample: all (every light), uniform, power, "
                 "irradiance (by unoccluded Le F at the shading point), bvh (pbrt-v4's light BVH) "
                 "or tree (a light tree with bounds of Le F, exact in clusters of 8); default: "
                 "the scene's integrator 'light_selection' string, else irradiance with "
                 "parallel/radial and power with cone")
      ->check(CLI::IsMember({"all", "uniform", "power", "irradiance", "bvh", "tree"}));
  app.add_flag("--pixel-center", pixel_center,
               "every camera ray through its pixel's centre, no filter jitter: two images then "
               "differ only by light transport");
  app.add_option("--sampler", sampler,
                 "independent | stratified | sobol (Owen-scrambled); default: the scene's sampler")
      ->check(CLI::IsMember({"independent", "stratified", "sobol"}));
  app.add_option("--seed", seed, "random seed (same seed, same image, any thread count)");
  app.add_option("--threads", threads, "worker threads (0 = all cores)")
      ->check(CLI::Range(0, 4096));
  app.add_option("--width", width, "film width override")->check(CLI::Range(1, 65536));
  app.add_option("--height", height, "film height override")->check(CLI::Range(1, 65536));
  app.add_option("-D,--define", defines,
                 "name=value: set a scene <default> parameter ($name); repeatable")
      ->allow_extra_args(false);
  std::string reference;
  app.add_option("--reference", reference,
                 "after rendering, print JSON on stdout: the RMSE against this image (.exr or "
                 ".pfm, same size as the render), and rmse_masked without the pixels that see an "
                 "emitter and their filter footprint");
  app.add_flag("-q,--quiet", quiet, "no progress bar and no final summary line");
  app.add_flag("--print-default-scene", print_scene, "print the built-in scene's XML and exit");
  return nusselt::cli::run(app, argc, argv, [&] {
    if (print_scene) {
      std::fputs(nr::default_scene_xml().c_str(), stdout);
      return 0;
    }
    std::map<std::string, std::string> defs;
    for (const std::string& d : defines) {
      const size_t eq = d.find('=');
      if (eq == std::string::npos || eq == 0)
        throw nusselt::cli::UsageError("-D expects name=value, got '" + d + "'");
      defs[d.substr(0, eq)] = d.substr(eq + 1);
    }
    const std::string ext = out.size() >= 4 ? out.substr(out.size() - 4) : "";
    if (ext != ".exr" && ext != ".pfm" && ext != ".png")
      throw nusselt::cli::UsageError("output '" + out + "': use a .exr, .pfm or .png file name");
    // fail before a long render, not after it: the output's folder must be writable
    const size_t slash = out.find_last_of('/');
    const std::string dir = slash == std::string::npos ? "." : out.substr(0, slash + 1);
    if (::access(dir.c_str(), W_OK) != 0)
      throw nusselt::cli::UsageError("cannot write '" + out + "': folder '" + dir +
                                     "' does not exist or is not writable");
    std::shared_ptr<const nr::Scene> scene;
    try {
      scene = scene_path.empty()
                  ? nr::load_scene_string(nr::default_scene_xml(), "<default scene>", defs)
                  : nr::load_scene_file(scene_path, defs);
    } catch (const nr::SceneError& e) {
      throw nusselt::cli::UsageError(e.what());
    }
    const nr::SceneInfo info = nr::scene_info(*scene);
    if (info.emitters == 0)
      throw nusselt::cli::UsageError(
          (scene_path.empty() ? std::string("<default scene>") : scene_path) +
          ": the scene has no emitters (nothing would be lit)");
    for (const std::string& wn : info.warnings) std::fprintf(stderr, "%s\n", wn.c_str());
    nr::RenderOptions opt;
    opt.spp = spp;
    opt.seed = seed;
    opt.threads = threads;
    opt.width = width, opt.height = height;
    opt.progress = !quiet;
    opt.pixel_centers = pixel_center;
    if (ls_opt->count())
      nusselt::parse_map(light.c_str(), &opt.light_sampling);
    else if (info.light_sampling)
      opt.light_sampling = *info.light_sampling;
    nr::LightSelection sel = nr::default_light_selection(opt.light_sampling);
    if (!selection.empty())
      nr::parse_light_selection(selection, &sel);
    else if (info.light_selection)
      sel = *info.light_selection;
    opt.light_selection = sel;
    if (!sampler.empty()) {
      nr::SamplerKind k;
      nr::parse_sampler(sampler, &k);
      opt.sampler = k;
    }
    // fail before a long render, not after it: the reference must be readable and match
    nr::Image ref;
    const int w = width ? width : info.width, h = height ? height : info.height;
    if (!reference.empty()) {
      try {
        ref = nr::read_image(reference);
      } catch (const std::exception& e) {
        throw nusselt::cli::UsageError(e.what());
      }
      if (ref.width != w || ref.height != h)
        throw nusselt::cli::UsageError("reference '" + reference + "' is " +
                                       std::to_string(ref.width) + "x" +
                                       std::to_string(ref.height) + ", the render would be " +
                                       std::to_string(w) + "x" + std::to_string(h));
      opt.passes = true; // the pixel classes give the emitter mask
    }
    const nr::RenderResult r = nr::render(*scene, opt);
    nr::write_image(out, r.image);
    if (!quiet)
      std::fprintf(
          stderr,
          "%s: %dx%d, %s light sampling, %s light selection, %.3f s, %llu samples, %.3g "
          "samples/s\n",
          out.c_str(), r.image.width, r.image.height, nusselt::map_name(opt.light_sampling),
          nr::light_selection_name(r.light_selection), r.seconds, (unsigned long long)r.samples,
          r.seconds > 0 ? double(r.samples) / r.seconds : 0.0);
    if (!reference.empty()) {
      const size_t pixels = size_t(r.image.width) * size_t(r.image.height);
      nlohmann::ordered_json j;
      j["light_sampling"] = nusselt::map_name(opt.light_sampling);
      j["light_selection"] = nr::light_selection_name(r.light_selection);
      j["spp"] = pixels ? r.samples / pixels : 0;
      j["seconds"] = r.seconds;
      j["rmse"] = nr::rmse(r.image, ref);
      // the pixels whose camera ray hits an emitter, grown by the filter's footprint
      double kept = 0;
      const double masked = nr::rmse_unmasked(
          r.image, ref,
          nr::emitter_mask(r.pixel_class, r.image.width, r.image.height, r.filter_radius), &kept);
      j["rmse_masked"] = masked;
      j["masked_kept"] = kept;
      j["mask"] = "emitter pixels and their filter footprint";
      j["mask_radius"] = r.filter_radius;
      j["filter"] = nr::filter_name(*scene);
      std::printf("%s\n", j.dump().c_str());
    }
    return 0;
  });
}
