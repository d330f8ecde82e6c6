// Scene parser tests: every supported element, and each error path (message with file:line).
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include <render.h>
#include <scene.h>

namespace nr = nusselt::render;

namespace {

std::shared_ptr<const nr::Scene> load(const std::string& body,
                                      const std::map<std::string, std::string>& defs = {},
                                      const std::string& base = ".") {
  return nr::load_scene_string("<scene version=\"3.0.0\">\n" + body + "\n</scene>\n", "t.xml", defs,
                               base);
}

// The body starts on line 2 of t.xml.
void expect_error(const std::string& body, int line, const std::string& what,
                  const std::map<std::string, std::string>& defs = {}) {
  try {
    load(body, defs);
    ADD_FAILURE() << "no error for: " << body;
  } catch (const nr::SceneError& e) {
    const std::string msg = e.what();
    EXPECT_EQ(msg.rfind("t.xml:" + std::to_string(line) + ": ", 0), 0u) << msg;
    EXPECT_NE(msg.find(what), std::string::npos) << msg;
  }
}

void expect_near(nr::V3 a, nr::V3 b, double tol = 1e-12) {
  EXPECT_NEAR(a.x, b.x, tol);
  EXPECT_NEAR(a.y, b.y, tol);
  EXPECT_NEAR(a.z, b.z, tol);
}

TEST(Parser, ValuesAndDefaults) {
  const std::string body = R"(<default name="r" value="0.25"/>
<default name="n" value="3"/>
<bsdf type="diffuse" id="a"><rgb name="reflectance" value="0.1 0.2 0.3"/></bsdf>
<bsdf type="diffuse" id="b"><rgb name="reflectance" value="0.1,0.2, 0.3"/></bsdf>
<bsdf type="diffuse" id="c"><rgb name="reflectance" value="$r"/></bsdf>
<bsdf type="diffuse" id="d"><spectrum name="reflectance" value="0.5"/></bsdf>
<shape type="sphere"><point name="center" value="1, 2, 3"/><float name="radius" value="$r"/><ref id="a"/></shape>
<shape type="sphere"><point name="center" x="4" z="6"/><ref name="bsdf" id="c"/></shape>
<sensor type="perspective"><sampler type="stratified"><integer name="sample_count" value="$n"/></sampler></sensor>
<integrator type="path"><integer name="max_depth" value="$n"/><boolean name="hide_emitters" value="true"/>
  <string name="light_sampling" value="parallel"/></integrator>)";
  auto s = load(body);
  ASSERT_EQ(s->bsdfs.size(), 4u);
  expect_near(s->bsdfs[0].reflectance, {0.1, 0.2, 0.3});
  expect_near(s->bsdfs[1].reflectance, {0.1, 0.2, 0.3});
  expect_near(s->bsdfs[2].reflectance, nr::V3(0.25));
  expect_near(s->bsdfs[3].reflectance, nr::V3(0.5));
  ASSERT_EQ(s->shapes.size(), 2u);
  expect_near(s->shapes[0].center, {1, 2, 3});
  EXPECT_EQ(s->shapes[0].radius, 0.25);
  EXPECT_EQ(s->shapes[0].bsdf, 0);
  expect_near(s->shapes[1].center, {4, 0, 6});
  EXPECT_EQ(s->shapes[1].radius, 1);
  EXPECT_EQ(s->shapes[1].bsdf, 2);
  EXPECT_EQ(s->spp, 3);
  EXPECT_EQ(s->sampler, nr::SamplerKind::stratified);
  EXPECT_EQ(s->integrator, "path");
  EXPECT_EQ(s->max_depth, 3);
  EXPECT_TRUE(s->hide_emitters);
  ASSERT_TRUE(s->light_sampling.has_value());
  EXPECT_EQ(*s->light_sampling, nusselt::Map::parallel);
  // -D overrides a <default>.
  s = load(body, {{"n", "7"}, {"r", "2"}});
  EXPECT_EQ(s->spp, 7);
  EXPECT_EQ(s->shapes[0].radius, 2);
}

TEST(Parser, Transforms) {
  auto s = load(R"(<shape type="sphere"><transform name="to_world">
  <scale value="2"/><translate x="1" y="2" z="3"/></transform></shape>
<shape type="sphere"><transform name="to_world">
  <translate x="1"/><rotate z="1" angle="90"/></transform></shape>
<shape type="sphere"><float name="radius" value="0.5"/><transform name="to_world">
  <matrix value="1 0 0 5  0 1 0 6  0 0 1 7  0 0 0 1"/></transform></shape>
<shape type="sphere"><transform name="to_world"><scale x="3" y="3" z="3"/>
  <rotate value="1, 1, 0" angle="33"/></transform></shape>)");
  expect_near(s->shapes[0].center, {1, 2, 3});
  EXPECT_NEAR(s->shapes[0].radius, 2, 1e-12);
  expect_near(s->shapes[1].center, {0, 1, 0}); // translate first, then rotate
  expect_near(s->shapes[2].center, {5, 6, 7});
  EXPECT_NEAR(s->shapes[2].radius, 0.5, 1e-12);
  EXPECT_NEAR(s->shapes[3].radius, 3, 1e-12);
  // lookat: Mitsuba's camera frame (x = left, y = up, z = forward).
  s = load(
      R"(<sensor type="perspective"><float name="fov" value="30"/><string name="fov_axis" value="y"/>
  <transform name="to_world"><lookat origin="1, 2, 3" target="1, 2, 0" up="0, 1, 0"/></transform>
  <film type="hdrfilm"><integer name="width" value="20"/><integer name="height" value="10"/>
  <rfilter type="tent"/></film></sensor>)");
  expect_near(s->camera_to_world.point({0, 0, 0}), {1, 2, 3});
  expect_near(s->camera_to_world.vector({0, 0, 1}), {0, 0, -1});
  expect_near(s->camera_to_world.vector({1, 0, 0}), {-1, 0, 0});
  EXPECT_EQ(s->fov, 30);
  EXPECT_EQ(s->fov_axis, "y");
  EXPECT_EQ(s->width, 20);
  EXPECT_EQ(s->height, 10);
  EXPECT_EQ(s->filter, nr::FilterKind::tent);
}

TEST(Parser, ShapesAndEmitters) {
  const std::string dir = ::testing::TempDir();
  {
    std::ofstream f(dir + "/nusselt_quad.obj");
    f << "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\n";
  }
  auto s = load(R"(<shape type="rectangle"><transform name="to_world"><scale value="2"/></transform>
  <emitter type="area"><rgb name="radiance" value="1, 2, 3"/></emitter></shape>
<shape type="cube"/>
<shape type="disk"><boolean name="flip_normals" value="true"/></shape>
<shape type="obj"><string name="filename" value="nusselt_quad.obj"/></shape>
<shape type="sphere"><emitter type="area"><rgb name="radiance" value="5"/></emitter></shape>
<shape type="sphere"><bsdf type="null"/></shape>
<emitter type="point"><point name="position" x="1" y="2" z="3"/><rgb name="intensity" value="4"/></emitter>
<emitter type="directional"><vector name="direction" x="0" y="0" z="-2"/><rgb name="irradiance" value="2"/></emitter>
<emitter type="directional"><vector name="direction" x="0" y="-1" z="0"/><rgb name="irradiance" value="2"/>
  <float name="angle" value="0.53"/></emitter>
<emitter type="constant"><rgb name="radiance" value="0.1"/></emitter>)",
                {}, dir);
  ASSERT_EQ(s->shapes.size(), 6u);
  EXPECT_EQ(s->shapes[0].face_normals.size(), 2u);
  EXPECT_NEAR(s->shapes[0].area, 16, 1e-12);
  expect_near(s->shapes[0].face_normals[0], {0, 0, 1});
  EXPECT_EQ(s->shapes[1].face_normals.size(), 12u);
  for (size_t t = 0; t < 12; ++t) { // outward normals
    const auto& sh = s->shapes[1];
    const nr::V3 c = sh.positions[sh.indices[3 * t]] + sh.positions[sh.indices[3 * t + 1]] +
                     sh.positions[sh.indices[3 * t + 2]];
    EXPECT_GT(nr::dot(c, sh.face_normals[t]), 0);
  }
  expect_near(s->shapes[2].face_normals[0], {0, 0, -1});
  EXPECT_EQ(s->shapes[3].face_normals.size(), 2u);
  EXPECT_EQ(s->shapes[5].bsdf, -1);
  ASSERT_EQ(s->emitters.size(), 6u);
  EXPECT_EQ(s->emitters[0].kind, nr::Emitter::Kind::mesh_area);
  EXPECT_EQ(s->emitters[1].kind, nr::Emitter::Kind::sphere_area);
  EXPECT_EQ(s->emitters[2].kind, nr::Emitter::Kind::point);
  expect_near(s->emitters[2].position, {1, 2, 3});
  EXPECT_TRUE(s->emitters[3].is_delta());
  expect_near(s->emitters[3].to_light, {0, 0, 1});
  EXPECT_FALSE(s->emitters[4].is_delta());
  EXPECT_NEAR(s->emitters[4].half_angle, 0.53 / 2 * M_PI / 180, 1e-15);
  EXPECT_EQ(s->suns.size(), 1u);
  EXPECT_EQ(s->environment, 5);
  std::remove((dir + "/nusselt_quad.obj").c_str());
}

TEST(Parser, Bsdfs) {
  auto s = load(R"(<bsdf type="twosided" id="t"><bsdf type="diffuse"/></bsdf>
<bsdf type="conductor"><string name="material" value="Au"/></bsdf>
<bsdf type="roughconductor"><rgb name="eta" value="0.2"/><rgb name="k" value="3"/>
  <float name="alpha" value="0.3"/><string name="distribution" value="ggx"/></bsdf>
<bsdf type="plastic"><float name="int_ior" value="1.5"/><float name="ext_ior" value="1"/></bsdf>
<bsdf type="roughplastic"><string name="int_ior" value="bk7"/><float name="alpha" value="0.2"/>
  <boolean name="nonlinear" value="true"/></bsdf>)");
  ASSERT_EQ(s->bsdfs.size(), 6u); // the nested diffuse, then twosided, ...
  EXPECT_TRUE(s->bsdfs[1].twosided);
  EXPECT_EQ(s->bsdfs[2].kind, nr::Bsdf::Kind::conductor);
  EXPECT_NEAR(s->bsdfs[2].k.x, 3.983, 1e-9);
  EXPECT_EQ(s->bsdfs[3].kind, nr::Bsdf::Kind::roughconductor);
  EXPECT_TRUE(s->bsdfs[3].ggx);
  EXPECT_EQ(s->bsdfs[3].alpha, 0.3);
  EXPECT_NEAR(s->bsdfs[4].ior, 1.5, 1e-12);
  EXPECT_FALSE(s->bsdfs[5].ggx); // Mitsuba's default distribution is Beckmann
  EXPECT_TRUE(s->bsdfs[5].nonlinear);
  EXPECT_NEAR(s->bsdfs[5].ior, 1.5046 / 1.000277, 1e-12);
}

TEST(Parser, SensorSamplersAndWarnings) {
  for (const char* t : {"multijitter", "ldsampler"}) {
    auto s = load(std::string("<sensor type=\"perspective\"><sampler type=\"") + t +
                  "\"><integer name=\"sample_count\" value=\"8\"/></sampler></sensor>");
    EXPECT_EQ(s->sampler, nr::SamplerKind::sobol);
    EXPECT_EQ(s->spp, 8);
  }
  auto s = load(R"(<sensor type="perspective"><film type="hdrfilm">
  <string name="pixel_format" value="rgba"/><rfilter type="gaussian"/></film></sensor>
<integrator type="direct"><integer name="shading_samples" value="3"/></integrator>)");
  ASSERT_EQ(s->warnings.size(), 1u);
  EXPECT_NE(s->warnings[0].find("t.xml:3: warning: ignoring parameter 'pixel_format'"),
            std::string::npos)
      << s->warnings[0];
  EXPECT_EQ(s->filter, nr::FilterKind::gaussian);
  EXPECT_EQ(s->emitter_samples, 3);
  EXPECT_EQ(s->bsdf_samples, 3);
}

// A published Mitsuba 3 scene, unchanged, with <path> and <include>: every name resolves
// against the top-level scene's folder and the <path> folders (a broken decoy mesh next to
// the included file must not be picked up).
TEST(Parser, PublishedSceneWithPathAndInclude) {
  const std::string file = std::string(NUSSELT_TEST_DATA_DIR) + "/veach/veach_mis_direct.xml";
  auto s = nr::load_scene_file(file);
  ASSERT_EQ(s->shapes.size(), 10u);
  EXPECT_EQ(s->emitters.size(), 5u);
  EXPECT_EQ(s->integrator, "direct");
  EXPECT_EQ(s->spp, 64); // the included file's <default>
  EXPECT_EQ(s->width, 768);
  EXPECT_EQ(s->fov_axis, "smaller");
  const double alphas[] = {0.005, 0.02, 0.05, 0.1};
  for (int i = 0; i < 4; ++i) {
    const nr::Shape& plate = s->shapes[size_t(5 + i)];
    EXPECT_EQ(plate.face_normals.size(), 2u);
    const nr::Bsdf& b = s->bsdfs[size_t(plate.bsdf)];
    EXPECT_EQ(b.kind, nr::Bsdf::Kind::roughplastic);
    EXPECT_EQ(b.alpha, alphas[i]);
    EXPECT_NEAR(b.ior, 2 / 1.000277, 1e-12);
  }
  // -D reaches the included file's parameters
  EXPECT_EQ(nr::load_scene_file(file, {{"spp", "3"}})->spp, 3);
}

TEST(ParserErrors, IncludePathAndDefines) {
  const std::string dir = ::testing::TempDir() + "/nusselt_include";
  std::filesystem::create_directories(dir + "/inc");
  std::filesystem::create_directories(dir + "/meshes");
  const auto write = [&](const std::string& name, const std::string& text) {
    std::ofstream(dir + "/" + name) << text;
  };
  write("inc/bad.xml", "<scene version=\"3.0.0\">\n\n<shape type=\"cube\">\n"
                       "<float name=\"size\" value=\"1\"/></shape></scene>\n");
  write("inc/self.xml", "<scene version=\"3.0.0\"><include filename=\"inc/self.xml\"/></scene>");
  write("inc/shape.xml", "<shape type=\"obj\"><string name=\"filename\" value=\"q.obj\"/></shape>");
  write("meshes/q.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nf 1 2 3\n");
  const auto error = [&](const std::string& body,
                         const std::map<std::string, std::string>& d = {}) {
    try {
      load(body, d, dir);
    } catch (const nr::SceneError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  std::string e = error("<include filename=\"inc/missing.xml\"/>");
  EXPECT_EQ(e.rfind("t.xml:2: included file 'inc/missing.xml' not found", 0), 0u) << e;
  e = error("<include filename=\"inc/bad.xml\"/>"); // the included file's own name and line
  EXPECT_NE(e.find("inc/bad.xml:4: unknown parameter 'size'"), std::string::npos) << e;
  e = error("<include filename=\"inc/self.xml\"/>");
  EXPECT_NE(e.find("nested more than 15 deep"), std::string::npos) << e;
  e = error("\n<path value=\"nowhere\"/>");
  EXPECT_EQ(e.rfind("t.xml:3: <path>: folder 'nowhere' not found", 0), 0u) << e;
  // a non-<scene> root is one element; its mesh is found through the <path>
  auto s = load("<path value=\"meshes\"/><include filename=\"inc/shape.xml\"/>", {}, dir);
  EXPECT_EQ(s->shapes.size(), 1u);
  e = error("<include filename=\"inc/shape.xml\"/>");
  EXPECT_NE(e.find("inc/shape.xml:1: cannot open OBJ file 'q.obj'"), std::string::npos) << e;
  // -D of a name the scene neither declares nor uses is a typo
  e = error("<default name=\"r\" value=\"1\"/>", {{"r", "2"}, {"radus", "3"}});
  EXPECT_NE(e.find("no parameter 'radus'"), std::string::npos) << e;
  EXPECT_EQ(e.find("'r'"), std::string::npos) << e;
  EXPECT_EQ(
      error("<shape type=\"sphere\"><float name=\"radius\" value=\"$q\"/></shape>", {{"q", "2"}}),
      "no error"); // used without a <default>
}

TEST(Parser, LightSelection) {
  for (const char* v : {"all", "uniform", "power", "irradiance"}) {
    auto s =
        load(std::string("<integrator type=\"path\"><string name=\"light_selection\" value=\"") +
             v + "\"/></integrator>");
    ASSERT_TRUE(s->light_selection.has_value());
    EXPECT_STREQ(nr::light_selection_name(*s->light_selection), v);
  }
  EXPECT_FALSE(load("<integrator type=\"direct\"/>")->light_selection.has_value());
  expect_error("<integrator type=\"direct\">\n<string name=\"light_selection\" "
               "value=\"random\"/></integrator>",
               3,
               "unknown light_selection 'random' (all, uniform, power, irradiance, bvh or tree)");
}

TEST(ParserErrors, EachCaseNamesFileAndLine) {
  expect_error("<shape type=\"sphere\">\n</shap>", 3, "malformed XML");
  expect_error("<texture type=\"noise\"/>", 2, "unknown texture plugin \"noise\"");
  expect_error("<texture type=\"bitmap\"/>", 2, "needs a 'filename' string");
  expect_error("<shape type=\"cylinder\"/>", 2, "unknown shape plugin \"cylinder\"");
  expect_error("\n<bsdf type=\"velvet\"/>", 3, "unknown BSDF plugin \"velvet\"");
  expect_error("<emitter type=\"projector\"/>", 2, "unknown emitter plugin \"projector\"");
  expect_error("<sensor type=\"thinlens\"/>", 2, "unknown sensor plugin");
  expect_error("<sensor type=\"perspective\"><film type=\"ldrfilm\"/></sensor>", 2,
               "unknown film plugin");
  expect_error("<sensor type=\"perspective\"><sampler type=\"halton\"/></sensor>", 2,
               "unknown sampler plugin");
  expect_error("<sensor type=\"perspective\"><film type=\"hdrfilm\">\n<rfilter "
               "type=\"lanczos\"/></film></sensor>",
               3, "unknown rfilter plugin");
  expect_error("<integrator type=\"volpath\"/>", 2, "unknown integrator plugin");
  expect_error("<bsdf type=\"diffuse\">\n<float name=\"roughness\" value=\"1\"/></bsdf>", 3,
               "unknown parameter 'roughness'");
  expect_error("<shape type=\"sphere\"><float name=\"radius\" value=\"nan\"/></shape>", 2,
               "NaN or infinite");
  expect_error("<shape type=\"sphere\"><float name=\"radius\" value=\"inf\"/></shape>", 2,
               "NaN or infinite");
  expect_error("<shape type=\"sphere\"><float name=\"radius\" value=\"1x\"/></shape>", 2,
               "cannot parse '1x'");
  expect_error("<shape type=\"sphere\"><float name=\"radius\" value=\"-1\"/></shape>", 2,
               "radius must be positive");
  expect_error("<shape type=\"sphere\"><float name=\"radius\" value=\"$rr\"/></shape>", 2,
               "undefined parameter '$rr'");
  expect_error("<shape type=\"sphere\"><float name=\"radius\" value=\"$r\"/></shape>", 2,
               "NaN or infinite", {{"r", "nan"}});
  expect_error("<shape type=\"sphere\"><rgb name=\"radius\" value=\"1\"/></shape>", 2,
               "wrong type");
  expect_error("<shape type=\"sphere\"><ref id=\"nope\"/></shape>", 2, "unknown id 'nope'");
  expect_error("<bsdf type=\"diffuse\" id=\"a\"/>\n<bsdf type=\"diffuse\" id=\"a\"/>", 3,
               "duplicate id");
  expect_error("<shape type=\"obj\">\n<string name=\"filename\" value=\"missing.obj\"/></shape>", 3,
               "cannot open OBJ file");
  expect_error("<shape type=\"obj\"/>", 2, "needs a 'filename'");
  expect_error("<emitter type=\"area\"/>", 2, "must be nested in a <shape>");
  expect_error("<bsdf type=\"conductor\"><string name=\"material\" value=\"Unobtainium\"/></bsdf>",
               2, "unknown conductor material");
  expect_error("<bsdf type=\"roughplastic\"><string name=\"distribution\" value=\"phong\"/></bsdf>",
               2, "unknown microfacet distribution");
  expect_error("<sensor type=\"perspective\"><sampler type=\"independent\">"
               "<integer name=\"sample_count\" value=\"2.5\"/></sampler></sensor>",
               2, "must be an integer");
  expect_error("<shape type=\"sphere\"><transform name=\"to_world\"><shear "
               "value=\"1\"/></transform></shape>",
               2, "unknown transform operation <shear>");
  expect_error("<shape type=\"sphere\"><transform name=\"to_world\"><matrix value=\"1 2 "
               "3\"/></transform></shape>",
               2, "needs 16");
  expect_error("<shape type=\"cube\"><boolean name=\"flip_normals\" value=\"maybe\"/></shape>", 2,
               "true or false");
  expect_error("<integrator type=\"direct\"><string name=\"light_sampling\" "
               "value=\"uniform\"/></integrator>",
               2, "unknown light_sampling");
  expect_error("<shape type=\"sphere\"><shape type=\"sphere\"/></shape>", 2,
               "unexpected element <shape>");
  EXPECT_THROW(nr::load_scene_string("<notascene/>", "t.xml"), nr::SceneError);
  try {
    nr::load_scene_file("/nonexistent/scene.xml");
    ADD_FAILURE();
  } catch (const nr::SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/scene.xml: cannot open"), std::string::npos);
  }
}

} // namespace
