// The built sensor plugins, loaded the way the host loads them (dlopen + haptex_plugin_entry from
// HAPTEX_PLUGIN_DIR), created with their declared defaults and stepped on hand-made world views:
// a 23 mm ball pressed with 0.3 N against the flat left pad and the round (25 mm) right pad,
// with the ball's exact signed distance as the shape query.
//  - tactile_array: the image integrates to the contact's normal force (1 %), the centroid lies
//    within 0.1 mm of the true contact, centred or not;
//  - fingertip_force: truth equals the contact wrench, the first-order low-pass has the right step
//    response, and intrinsic contact sensing recovers the contact point exactly without noise
//    (also with friction), and within its noise with the defaults;
//  - dynamic: a flat pad slid over a rippled plane, h(x) = A sin(2πx/λ), reads the skin
//    acceleration A (2πV/λ)² through its band-pass, and a stress rate linear in V.
#include <haptex/dynamic_sensing.hpp>
#include <haptex/plugin_abi.h>

#include <dlfcn.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <map>
#include <new>
#include <memory>
#include <string>
#include <vector>

// Allocation counter for the no-allocation checks: replaces the global operator new of this test
// program, which the plugins' own calls resolve to as well.
namespace {
bool g_count_allocations = false;
long g_allocations = 0;
}  // namespace

// GCC pairs the replaced new with its inlined callers' deletes and warns of a malloc/delete
// mismatch that is not there: the replacements are a matched malloc/free pair.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
void* operator new(std::size_t size) {
  if (g_count_allocations) ++g_allocations;
  if (void* p = std::malloc(size ? size : 1)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
#pragma GCC diagnostic pop

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kBall_m = 0.023;
constexpr double kForce_N = 0.3;
constexpr double kRoundTip_m = 0.025;
constexpr double kPenetration_m = 3e-4;

// ---------------------------------------------------------------- a minimal host

struct Library {
  void* handle = nullptr;
  const haptex_plugin_descriptor* descriptor = nullptr;
  std::string error;
  Library(const std::string& file, const std::string& name) {
    const std::string path = std::string(HAPTEX_PLUGIN_DIR) + "/" + file;
    handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!handle) {
      error = std::string("dlopen ") + path + ": " + dlerror();
      return;
    }
    auto entry = reinterpret_cast<haptex_plugin_entry_fn>(dlsym(handle, HAPTEX_PLUGIN_ENTRY_SYMBOL));
    if (!entry) {
      error = "no entry symbol in " + path;
      return;
    }
    const haptex_plugin_library* lib = entry();
    if (lib->abi_version != HAPTEX_PLUGIN_ABI_VERSION || lib->scalar_size != sizeof(double)) {
      error = "ABI mismatch in " + path;
      return;
    }
    for (uint32_t i = 0; i < lib->num_descriptors; ++i)
      if (std::strcmp(lib->descriptors[i]->name, name.c_str()) == 0) descriptor = lib->descriptors[i];
    if (!descriptor) error = name + " not in " + path;
  }
  ~Library() {
    if (handle) dlclose(handle);
  }
};

// Parameter values: the declared defaults, with overrides by name.
struct ParamSet {
  std::vector<haptex_param_value> values;
  std::vector<std::string> strings;
  ParamSet(const haptex_plugin_descriptor& d, const std::map<std::string, double>& numbers = {}) {
    strings.reserve(d.num_params);
    for (uint32_t i = 0; i < d.num_params; ++i) {
      const haptex_param_decl& p = d.params[i];
      haptex_param_value v{p.name, p.default_number, nullptr};
      if (p.type == HAPTEX_PARAM_STRING) {
        strings.emplace_back(p.default_string ? p.default_string : "");
        v.string = strings.back().c_str();
      }
      const auto it = numbers.find(p.name);
      if (it != numbers.end()) v.number = it->second;
      values.push_back(v);
    }
  }
};

struct Instance {
  const haptex_plugin_descriptor* d;
  void* handle = nullptr;
  haptex_error error{};
  Instance(const haptex_plugin_descriptor* desc, const ParamSet& params) : d(desc) {
    handle = d->create(params.values.data(), static_cast<uint32_t>(params.values.size()), &error);
  }
  ~Instance() {
    if (handle) d->destroy(handle);
  }
  double channel(const std::string& name) {
    const haptex_channels* ch = d->channels(handle);
    for (int i = 0; i < ch->count; ++i)
      if (name == ch->names[i]) return ch->values[i];
    ADD_FAILURE() << "no channel " << name;
    return std::nan("");
  }
};

// splitmix64 + Box–Muller: a deterministic stand-in for the trial's stream
struct TestRng {
  uint64_t state = 0x1234abcdULL;
  static uint64_t next(void* c) {
    uint64_t z = (static_cast<TestRng*>(c)->state += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  }
  static double uniform(void* c) { return static_cast<double>(next(c) >> 11) * 0x1.0p-53; }
  static double normal(void* c) {
    const double u1 = 1.0 - uniform(c), u2 = uniform(c);
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * kPi * u2);
  }
  static void normal_fill(void* c, double* out, int32_t n) {
    for (int32_t i = 0; i < n; ++i) out[i] = normal(c);
  }
  haptex_rng stream() { return haptex_rng{this, &next, &uniform, &normal, &normal_fill}; }
};

struct Ball {
  double radius_m = kBall_m;
  static double sdf(void* c, double x, double y, double z) {
    return std::sqrt(x * x + y * y + z * z) - static_cast<Ball*>(c)->radius_m;
  }
  // the exact ray query (haptex_shape_query::ray_gap_m) of the ball: |p + t n| = R
  static double ray_gap(void* c, double x, double y, double z, double nx, double ny, double max_gap_m) {
    const double R = static_cast<Ball*>(c)->radius_m;
    const double b = x * nx + y * ny, q = x * x + y * y + z * z - R * R, disc = b * b - q;
    if (q > 0.0) {  // outside: the entry ahead
      if (!(disc > 0.0) || -b - std::sqrt(disc) < 0.0) return std::numeric_limits<double>::infinity();
      const double t = -b - std::sqrt(disc);
      return t > max_gap_m ? std::numeric_limits<double>::infinity() : t;
    }
    return -b - std::sqrt(disc);  // inside: back along −n to the surface
  }
};

// ---------------------------------------------------------------- the scene

// Ball at X_WO; the left (flat) pad faces +x from the ball's left, the right (round) pad faces −x
// from its right, each overlapping the ball by kPenetration_m, with the contacts shifted along the
// pads by the given offsets (u, in the pad's frame A).
struct Scene {
  haptex_world_view view{};
  Ball ball;
  TestRng rng;

  Scene(double left_u_m, double right_u_m, double left_tangential_N = 0.0) {
    view.struct_size = sizeof(haptex_world_view);
    view.time_step_s = 1e-3;
    view.X_WO = {0.0, 0.06, 0.0};
    for (int f = 0; f < HAPTEX_NUM_FINGERS; ++f) {
      haptex_finger_state& s = view.fingers[f];
      s.tip_half_width_m = 0.01;
      s.tip_offset_m = 0.004;
      for (int j = 0; j < HAPTEX_JOINTS_PER_FINGER; ++j) s.link_length_m[j] = 0.03;
    }
    // left: flat, tip frame theta = 0 (normal +x, u along +y); the ball's nearest point to the pad
    // plane is at the ball centre's height, so a contact at u means the pad centre is u below it
    haptex_finger_state& L = view.fingers[HAPTEX_FINGER_LEFT];
    L.tip_shape = HAPTEX_TIP_FLAT;
    L.tip_radius_m = 0.0;
    L.X_WT = {-kBall_m + kPenetration_m, 0.06 - left_u_m, 0.0};
    // right: round R = 25 mm, tip frame theta = π (normal −x, u along −y). The arc centre sits on
    // the line through the ball centre at angle φ = u/R from the pad normal.
    haptex_finger_state& Rf = view.fingers[HAPTEX_FINGER_RIGHT];
    Rf.tip_shape = HAPTEX_TIP_ROUND;
    Rf.tip_radius_m = kRoundTip_m;
    const double phi = right_u_m / kRoundTip_m;
    const double centre_distance = kBall_m + kRoundTip_m - kPenetration_m;
    // arc centre C = O + centre_distance * (cos(−φ), sin(−φ)) seen from the ball along +x, rotated
    // so that the contact direction from C is the pad normal rotated by φ
    const double theta_T = kPi;
    const double nx = std::cos(theta_T + phi), ny = std::sin(theta_T + phi);  // contact dir from C
    const double cx = view.X_WO.x_m - centre_distance * nx, cy = view.X_WO.y_m - centre_distance * ny;
    Rf.X_WT = {cx + kRoundTip_m * std::cos(theta_T), cy + kRoundTip_m * std::sin(theta_T), theta_T};

    // contacts: body a = object, body b = distal link; n_W from b into a
    auto add = [&](int finger, haptex_vec2 p_on_link, haptex_vec2 n_W, double tangential_N) {
      haptex_contact& c = view.contacts[view.num_contacts++];
      c.body_a = {HAPTEX_BODY_OBJECT, -1, -1, 0};
      c.body_b = {HAPTEX_BODY_FINGER_LINK, finger, 2, 0};
      c.p_W_on_b = p_on_link;
      c.p_W_on_a = {p_on_link.x - kPenetration_m * n_W.x, p_on_link.y - kPenetration_m * n_W.y};
      c.n_W = n_W;
      c.normal_force_N = kForce_N;
      c.tangential_force_N = tangential_N;
      c.penetration_m = kPenetration_m;
    };
    add(HAPTEX_FINGER_LEFT, {L.X_WT.x_m, 0.06}, {1.0, 0.0}, left_tangential_N);
    add(HAPTEX_FINGER_RIGHT, {cx + kRoundTip_m * nx, cy + kRoundTip_m * ny}, {nx, ny}, 0.0);
  }

  haptex_sensor_input input(bool with_ray_query = false) {
    return haptex_sensor_input{&view, rng.stream(),
                               haptex_shape_query{&ball, &Ball::sdf, with_ray_query ? &Ball::ray_gap : nullptr}};
  }
};

double image_sum_N(const haptex_tactile_frame& f, bool truth) {
  double sum = 0.0;
  for (int i = 0; i < f.rows * f.cols; ++i) sum += (truth ? f.pressure_true_Pa[i] : f.pressure_Pa[i]);
  return sum * f.pitch_m * f.pitch_m;
}

// ---------------------------------------------------------------- tactile array

class TactilePlugin : public ::testing::Test {
 protected:
  Library lib{"tactile_array.so", "haptex.sensor.tactile_array"};
  void SetUp() override { ASSERT_TRUE(lib.descriptor) << lib.error; }
};

TEST_F(TactilePlugin, DefaultsGiveTheContactForceAndLocation) {
  const ParamSet params(*lib.descriptor);
  Instance sensor(lib.descriptor, params);
  ASSERT_TRUE(sensor.handle) << sensor.error.message;
  for (double u : {0.0, 1.3e-3, -0.7e-3}) {
    Scene scene(u, -u);
    ASSERT_EQ(lib.descriptor->reset(sensor.handle, &scene.view, &sensor.error), HAPTEX_OK);
    haptex_sensor_output out{};
    const haptex_sensor_input in = scene.input();
    ASSERT_EQ(lib.descriptor->step(sensor.handle, &in, &out, &sensor.error), HAPTEX_OK) << sensor.error.message;
    ASSERT_EQ(out.num_tactile, 2);
    for (int f = 0; f < 2; ++f) {
      const haptex_tactile_frame& frame = out.tactile[f];
      SCOPED_TRACE("finger " + std::to_string(f) + " u " + std::to_string(u));
      EXPECT_EQ(frame.finger, f);
      EXPECT_EQ(frame.rows, 8);
      EXPECT_EQ(frame.cols, 8);
      EXPECT_EQ(frame.in_contact, 1);
      const double u_true = f == 0 ? u : -u;
      EXPECT_NEAR(frame.true_contact_u_m, u_true, 1e-9);
      // noise-free image: exactly the applied normal force (the kernel's reach stays on the array)
      EXPECT_NEAR(image_sum_N(frame, true), kForce_N, 0.01 * kForce_N);
      // measured: σ_n = 200 Pa on 64 elements of 4 mm² gives σ_F = 6.4 mN
      EXPECT_NEAR(frame.total_force_N, kForce_N, 4 * 6.4e-3);
      EXPECT_NEAR(image_sum_N(frame, false), frame.total_force_N, 1e-12);
      EXPECT_NEAR(frame.centroid_u_m, u_true, 0.1e-3);
      EXPECT_NEAR(frame.centroid_v_m, 0.0, 0.1e-3);
      for (int i = frame.rows * frame.cols; i < HAPTEX_MAX_TACTILE_ELEMENTS; ++i)
        ASSERT_TRUE(std::isnan(frame.pressure_Pa[i]));
    }
    EXPECT_NEAR(sensor.channel("left_tactile_force_true_N"), kForce_N, 1e-15);
    EXPECT_NEAR(sensor.channel("left_tactile_centroid_u_m"), out.tactile[0].centroid_u_m, 0.0);
    EXPECT_EQ(sensor.channel("right_tactile_in_contact"), 1.0);
    const double sharpness = sensor.channel("left_tactile_sharpness");
    EXPECT_GT(sharpness, 0.05);
    EXPECT_LT(sharpness, 0.5);
    // Winkler indentation of the flat pad on the 23 mm ball, δ = sqrt(F / (π k_w R)) = 52.6 µm,
    // from the deepest sub-grid cell: for the centred contact h/2 off the apex in u and v, so
    // h²/4R = 4.8 µm shallower at h = 2/3 mm (elsewhere up to that)
    const double h = 0.002 / 3.0;
    const double expected = std::sqrt(kForce_N / (kPi * 1.5e9 * kBall_m)) - (u == 0.0 ? h * h / (4.0 * kBall_m) : 0.0);
    EXPECT_NEAR(sensor.channel("left_tactile_indentation_m"), expected, u == 0.0 ? 0.01 * 52.6e-6 : h * h / (4.0 * kBall_m));
  }
}

// With the host's exact ray query the plugin takes one call per sub-grid cell instead of
// marching on the distance; the images are the same to within the marching's tolerance (1e-9 m
// of gap, 1.5 Pa of pressure at k_w = 1.5e9 Pa/m), and the same noise is drawn.
TEST_F(TactilePlugin, ExactRayQueryGivesTheMarchedImages) {
  const ParamSet params(*lib.descriptor);
  for (double u : {0.0, 1.3e-3, -0.7e-3}) {
    Instance marched(lib.descriptor, params), exact(lib.descriptor, params);
    ASSERT_TRUE(marched.handle && exact.handle);
    Scene a(u, -u), b(u, -u);
    ASSERT_EQ(lib.descriptor->reset(marched.handle, &a.view, &marched.error), HAPTEX_OK);
    ASSERT_EQ(lib.descriptor->reset(exact.handle, &b.view, &exact.error), HAPTEX_OK);
    haptex_sensor_output out_a{}, out_b{};
    const haptex_sensor_input in_a = a.input(false), in_b = b.input(true);
    ASSERT_EQ(lib.descriptor->step(marched.handle, &in_a, &out_a, &marched.error), HAPTEX_OK);
    ASSERT_EQ(lib.descriptor->step(exact.handle, &in_b, &out_b, &exact.error), HAPTEX_OK);
    ASSERT_EQ(out_a.num_tactile, 2);
    ASSERT_EQ(out_b.num_tactile, 2);
    for (int f = 0; f < 2; ++f) {
      const haptex_tactile_frame &fa = out_a.tactile[f], &fb = out_b.tactile[f];
      double peak = 0.0;
      for (int i = 0; i < 64; ++i) peak = std::max(peak, fa.pressure_true_Pa[i]);
      ASSERT_GT(peak, 1e3);
      for (int i = 0; i < 64; ++i) EXPECT_NEAR(fb.pressure_true_Pa[i], fa.pressure_true_Pa[i], 2.0) << "finger " << f << " element " << i;
      EXPECT_NEAR(image_sum_N(fb, true), image_sum_N(fa, true), 1e-9);
      EXPECT_NEAR(fb.centroid_u_m, fa.centroid_u_m, 1e-6);
    }
  }
}

// A host whose stream has no batch call (normal_fill NULL) gets the same images, one normal()
// per draw.
TEST_F(TactilePlugin, AStreamWithoutTheBatchCallGivesTheSameImages) {
  const ParamSet params(*lib.descriptor);
  Instance batch(lib.descriptor, params), single(lib.descriptor, params);
  ASSERT_TRUE(batch.handle && single.handle);
  Scene a(0.4e-3, -0.4e-3), b(0.4e-3, -0.4e-3);
  ASSERT_EQ(lib.descriptor->reset(batch.handle, &a.view, &batch.error), HAPTEX_OK);
  ASSERT_EQ(lib.descriptor->reset(single.handle, &b.view, &single.error), HAPTEX_OK);
  haptex_sensor_output out_a{}, out_b{};
  const haptex_sensor_input in_a = a.input();
  haptex_sensor_input in_b = b.input();
  in_b.rng.normal_fill = nullptr;
  ASSERT_EQ(lib.descriptor->step(batch.handle, &in_a, &out_a, &batch.error), HAPTEX_OK);
  ASSERT_EQ(lib.descriptor->step(single.handle, &in_b, &out_b, &single.error), HAPTEX_OK) << single.error.message;
  for (int f = 0; f < 2; ++f)
    for (int i = 0; i < 64; ++i) ASSERT_EQ(out_a.tactile[f].pressure_Pa[i], out_b.tactile[f].pressure_Pa[i]);
}

TEST_F(TactilePlugin, NoContactGivesNoiseOnlyAndNaNLocations) {
  const ParamSet params(*lib.descriptor);
  Instance sensor(lib.descriptor, params);
  ASSERT_TRUE(sensor.handle) << sensor.error.message;
  Scene scene(0.0, 0.0);
  scene.view.num_contacts = 0;
  haptex_sensor_output out{};
  const haptex_sensor_input in = scene.input();
  ASSERT_EQ(lib.descriptor->step(sensor.handle, &in, &out, &sensor.error), HAPTEX_OK);
  for (int f = 0; f < 2; ++f) {
    EXPECT_EQ(out.tactile[f].in_contact, 0);
    EXPECT_TRUE(std::isnan(out.tactile[f].centroid_u_m));
    EXPECT_TRUE(std::isnan(out.tactile[f].true_contact_u_m));
    EXPECT_NEAR(out.tactile[f].total_force_N, 0.0, 4 * 6.4e-3);
  }
}

TEST_F(TactilePlugin, ContactsOffThePadAndAMissingShapeQuery) {
  const ParamSet params(*lib.descriptor);
  Instance sensor(lib.descriptor, params);
  ASSERT_TRUE(sensor.handle) << sensor.error.message;
  // the left contact moved onto the link's side, 5 mm behind the pad: no image, no true contact
  Scene scene(0.0, 0.0);
  scene.view.contacts[0].p_W_on_b.x -= 0.005;
  haptex_sensor_output out{};
  haptex_sensor_input in = scene.input();
  ASSERT_EQ(lib.descriptor->step(sensor.handle, &in, &out, &sensor.error), HAPTEX_OK);
  EXPECT_EQ(out.tactile[0].in_contact, 0);
  EXPECT_TRUE(std::isnan(out.tactile[0].true_contact_u_m));
  EXPECT_EQ(sensor.channel("left_tactile_force_true_N"), 0.0);
  EXPECT_EQ(out.tactile[1].in_contact, 1);
  // the pad 3 mm away from the ball although Bullet reported a contact on it: no image
  Scene far(0.0, 0.0);
  far.view.fingers[0].X_WT.x_m -= 0.003;
  far.view.contacts[0].p_W_on_b.x -= 0.003;
  in = far.input();
  ASSERT_EQ(lib.descriptor->step(sensor.handle, &in, &out, &sensor.error), HAPTEX_OK);
  EXPECT_EQ(out.tactile[0].in_contact, 0);
  // without the host's shape query the step fails loudly
  in.object_shape.signed_distance_m = nullptr;
  EXPECT_EQ(lib.descriptor->step(sensor.handle, &in, &out, &sensor.error), HAPTEX_ERROR);
  EXPECT_NE(std::string(sensor.error.message).find("shape query"), std::string::npos) << sensor.error.message;
  // a shape query that answers NaN where the array looks fails the step, with the exact ray
  // query and without it
  struct NaNShape {
    static double sdf(void*, double, double, double) { return std::numeric_limits<double>::quiet_NaN(); }
    static double ray_gap(void*, double, double, double, double, double, double) {
      return std::numeric_limits<double>::quiet_NaN();
    }
  };
  for (const bool with_ray_query : {false, true}) {
    Scene touching(0.0, 0.0);
    in = touching.input(with_ray_query);
    // (with the ray query only that answers NaN: the distance is the ball's)
    if (with_ray_query)
      in.object_shape.ray_gap_m = &NaNShape::ray_gap;
    else
      in.object_shape.signed_distance_m = &NaNShape::sdf;
    EXPECT_EQ(lib.descriptor->step(sensor.handle, &in, &out, &sensor.error), HAPTEX_ERROR) << with_ray_query;
    EXPECT_NE(std::string(sensor.error.message).find("returned NaN"), std::string::npos) << sensor.error.message;
  }
}

TEST_F(TactilePlugin, OneFingerOnlyAndBadParametersFailCreate) {
  std::vector<haptex_param_value> values = ParamSet(*lib.descriptor).values;
  for (haptex_param_value& v : values)
    if (std::strcmp(v.name, "fingers") == 0) v.string = "right";
  haptex_error error{};
  void* h = lib.descriptor->create(values.data(), static_cast<uint32_t>(values.size()), &error);
  ASSERT_TRUE(h) << error.message;
  Scene scene(0.0, 0.0);
  haptex_sensor_output out{};
  const haptex_sensor_input in = scene.input();
  ASSERT_EQ(lib.descriptor->step(h, &in, &out, &error), HAPTEX_OK);
  EXPECT_EQ(out.num_tactile, 1);
  EXPECT_EQ(out.tactile[0].finger, HAPTEX_FINGER_RIGHT);
  EXPECT_EQ(lib.descriptor->channels(h)->count, 10);
  lib.descriptor->destroy(h);

  for (haptex_param_value& v : values)
    if (std::strcmp(v.name, "fingers") == 0) v.string = "middle";
  EXPECT_EQ(lib.descriptor->create(values.data(), static_cast<uint32_t>(values.size()), &error), nullptr);
  EXPECT_NE(std::string(error.message).find("fingers"), std::string::npos) << error.message;
}

TEST(SensorPlugins, StepsAllocateNothing) {
  Library tactile("tactile_array.so", "haptex.sensor.tactile_array");
  Library force("fingertip_force.so", "haptex.sensor.fingertip_force");
  ASSERT_TRUE(tactile.descriptor) << tactile.error;
  ASSERT_TRUE(force.descriptor) << force.error;
  Library dynamic("dynamic_sensors.so", "haptex.sensor.dynamic");
  ASSERT_TRUE(dynamic.descriptor) << dynamic.error;
  Instance a(tactile.descriptor, ParamSet(*tactile.descriptor));
  Instance b(force.descriptor, ParamSet(*force.descriptor));
  Instance c(dynamic.descriptor, ParamSet(*dynamic.descriptor, {{"release_mass_kg", 0.001}}));
  ASSERT_TRUE(a.handle && b.handle && c.handle);
  Scene scene(0.9e-3, -1.2e-3, 0.05);
  auto out = std::make_unique<haptex_sensor_output>();
  const haptex_sensor_input in = scene.input();
  ASSERT_EQ(tactile.descriptor->step(a.handle, &in, out.get(), &a.error), HAPTEX_OK);  // first step
  ASSERT_EQ(dynamic.descriptor->reset(c.handle, &scene.view, &c.error), HAPTEX_OK);
  ASSERT_EQ(dynamic.descriptor->step(c.handle, &in, out.get(), &c.error), HAPTEX_OK);
  g_allocations = 0;
  g_count_allocations = true;
  for (int k = 0; k < 200; ++k) {
    scene.view.X_WO.y_m = 0.06 + 1e-5 * (k % 13);  // the contact moves a little
    tactile.descriptor->step(a.handle, &in, out.get(), &a.error);
    force.descriptor->step(b.handle, &in, out.get(), &b.error);
    dynamic.descriptor->step(c.handle, &in, out.get(), &c.error);
  }
  const long during_steps = g_allocations;
  { std::vector<double> control(100); }  // the counter does see allocations
  g_count_allocations = false;
  EXPECT_EQ(during_steps, 0);
  EXPECT_EQ(g_allocations, 1);
}

// ---------------------------------------------------------------- fingertip force

class ForcePlugin : public ::testing::Test {
 protected:
  Library lib{"fingertip_force.so", "haptex.sensor.fingertip_force"};
  void SetUp() override { ASSERT_TRUE(lib.descriptor) << lib.error; }
};

TEST_F(ForcePlugin, NoiseFreeIntrinsicSensingRecoversTheContactOnBothTipShapes) {
  const ParamSet params(*lib.descriptor, {{"noise_N", 0.0}, {"moment_noise_Nm", 0.0}, {"bandwidth_Hz", 0.0}});
  Instance sensor(lib.descriptor, params);
  ASSERT_TRUE(sensor.handle) << sensor.error.message;
  for (double u : {0.0, 2.5e-3, -4e-3}) {
    for (double friction : {0.0, 0.12, -0.2}) {
      Scene scene(u, u, friction);
      haptex_sensor_output out{};
      const haptex_sensor_input in = scene.input();
      ASSERT_EQ(lib.descriptor->step(sensor.handle, &in, &out, &sensor.error), HAPTEX_OK);
      EXPECT_EQ(out.num_tactile, 0);
      SCOPED_TRACE("u " + std::to_string(u) + " friction " + std::to_string(friction));
      // left (flat, theta_T = 0): the force on the ball (body a) is N n + T t_W with n = (1, 0),
      // t_W = (0, 1): the tip exerts N along x_T and T along y_T
      EXPECT_NEAR(sensor.channel("left_force_normal_N"), kForce_N, 1e-12);
      EXPECT_NEAR(sensor.channel("left_force_normal_true_N"), kForce_N, 1e-12);
      EXPECT_NEAR(sensor.channel("left_force_tangential_N"), friction, 1e-12);
      EXPECT_NEAR(sensor.channel("left_force_x_N"), kForce_N, 1e-12);
      EXPECT_NEAR(sensor.channel("left_force_y_N"), friction, 1e-12);
      EXPECT_NEAR(sensor.channel("left_contact_u_true_m"), u, 1e-12);
      EXPECT_NEAR(sensor.channel("left_contact_u_m"), u, 1e-12);
      // right (round): the contact normal is the pad normal turned by φ = u/R
      EXPECT_NEAR(sensor.channel("right_force_normal_N"), kForce_N * std::cos(u / kRoundTip_m), 1e-12);
      EXPECT_NEAR(sensor.channel("right_force_tangential_N"), kForce_N * std::sin(u / kRoundTip_m), 1e-12);
      EXPECT_NEAR(sensor.channel("right_contact_u_true_m"), u, 1e-12);
      EXPECT_NEAR(sensor.channel("right_contact_u_m"), u, 1e-9);
    }
  }
}

TEST_F(ForcePlugin, LowPassStepResponseAndDefaultNoise) {
  const ParamSet params(*lib.descriptor, {{"noise_N", 0.0}, {"moment_noise_Nm", 0.0}});
  Instance sensor(lib.descriptor, params);
  Scene scene(0.0, 0.0);
  const int n_contacts = scene.view.num_contacts;
  const double alpha = 1.0 - std::exp(-2.0 * kPi * 200.0 * 1e-3);
  for (int k = 0; k < 6; ++k) {
    scene.view.num_contacts = k == 0 ? 0 : n_contacts;  // force steps from 0 to 0.3 N after tick 0
    haptex_sensor_output out{};
    const haptex_sensor_input in = scene.input();
    ASSERT_EQ(lib.descriptor->step(sensor.handle, &in, &out, &sensor.error), HAPTEX_OK);
    const double expected = kForce_N * (1.0 - std::pow(1.0 - alpha, k));
    EXPECT_NEAR(sensor.channel("left_force_normal_N"), expected, 1e-12) << k;
    EXPECT_NEAR(sensor.channel("left_force_normal_true_N"), k == 0 ? 0.0 : kForce_N, 1e-15);
  }
  // defaults: σ = 0.02 N per axis
  Instance noisy(lib.descriptor, ParamSet(*lib.descriptor));
  double sum = 0.0, sum2 = 0.0, u_sum2 = 0.0;
  const int ticks = 4000;
  for (int k = 0; k < ticks; ++k) {
    haptex_sensor_output out{};
    const haptex_sensor_input in = scene.input();
    ASSERT_EQ(lib.descriptor->step(noisy.handle, &in, &out, &noisy.error), HAPTEX_OK);
    const double e = noisy.channel("left_force_normal_N") - kForce_N;
    sum += e;
    sum2 += e * e;
    const double eu = noisy.channel("left_contact_u_m");
    u_sum2 += eu * eu;
  }
  EXPECT_NEAR(sum / ticks, 0.0, 4 * 0.02 / std::sqrt(ticks));
  EXPECT_NEAR(std::sqrt(sum2 / ticks), 0.02, 0.002);
  // flat tip: u = −m / f_n, σ_u ≈ σ_m / f_n = 1e-4 / 0.3 = 0.33 mm
  EXPECT_NEAR(std::sqrt(u_sum2 / ticks), 1e-4 / kForce_N, 0.05e-3);
}

// ---------------------------------------------------------------- dynamic sensors

// A plane rippled along x, y <= h(x) = A sin(2πx/λ) (object frame = world), with the left finger's
// flat pad facing down onto it (theta_T = −π/2: u along +x) at y = 0, pressed with force_N and
// slid along x at V. The ray query is exact for the pad's vertical rays.
struct RippledPlane {
  double amplitude_m, wavelength_m;
  static double sdf(void* c, double x, double y, double /*z*/) {
    const RippledPlane& r = *static_cast<RippledPlane*>(c);
    return y - r.amplitude_m * std::sin(2 * kPi * x / r.wavelength_m);
  }
  static double ray_gap(void* c, double x, double y, double z, double nx, double ny, double /*max_gap_m*/) {
    if (std::abs(nx) > 1e-12 || ny > -0.5) return std::numeric_limits<double>::quiet_NaN();  // vertical rays only
    return sdf(c, x, y, z);
  }
};

struct SlidingPad {
  haptex_world_view view{};
  RippledPlane plane;
  TestRng rng;
  SlidingPad(double amplitude_m, double wavelength_m, double force_N) : plane{amplitude_m, wavelength_m} {
    view.struct_size = sizeof(haptex_world_view);
    view.time_step_s = 1e-3;
    haptex_finger_state& L = view.fingers[HAPTEX_FINGER_LEFT];
    L.tip_shape = HAPTEX_TIP_FLAT;
    L.tip_half_width_m = 0.008;  // the pad covers 24 sub-grid columns: whole ripple periods
    view.num_contacts = 1;
    haptex_contact& c = view.contacts[0];
    c.body_a = {HAPTEX_BODY_OBJECT, -1, -1, 0};
    c.body_b = {HAPTEX_BODY_FINGER_LINK, HAPTEX_FINGER_LEFT, 2, 0};
    c.n_W = {0.0, -1.0};
    c.normal_force_N = force_N;
    move_to(0.0);
  }
  void move_to(double x_m) {
    view.fingers[HAPTEX_FINGER_LEFT].X_WT = {x_m, 0.0, -kPi / 2};
    view.contacts[0].p_W_on_b = {x_m, 0.0};
    view.contacts[0].p_W_on_a = {x_m, 0.0};
  }
  haptex_sensor_input input() {
    return haptex_sensor_input{&view, rng.stream(),
                               haptex_shape_query{&plane, &RippledPlane::sdf, &RippledPlane::ray_gap}};
  }
};

class DynamicPlugin : public ::testing::Test {
 protected:
  Library lib{"dynamic_sensors.so", "haptex.sensor.dynamic"};
  void SetUp() override { ASSERT_TRUE(lib.descriptor) << lib.error; }

  // Slides the pad at V for `ticks` and returns the named channel per tick.
  std::vector<double> slide(const ParamSet& params, double V_m_s, double amplitude_m, double wavelength_m,
                            int ticks, const std::string& name) {
    Instance sensor(lib.descriptor, params);
    EXPECT_TRUE(sensor.handle) << sensor.error.message;
    SlidingPad pad(amplitude_m, wavelength_m, 1.2);
    std::vector<double> out;
    if (!sensor.handle) return out;
    EXPECT_EQ(lib.descriptor->reset(sensor.handle, &pad.view, &sensor.error), HAPTEX_OK) << sensor.error.message;
    for (int k = 0; k < ticks; ++k) {
      pad.view.tick = static_cast<uint64_t>(k);
      pad.view.time_s = k * 1e-3;
      pad.move_to(V_m_s * k * 1e-3);
      haptex_sensor_output o{};
      const haptex_sensor_input in = pad.input();
      EXPECT_EQ(lib.descriptor->step(sensor.handle, &in, &o, &sensor.error), HAPTEX_OK) << sensor.error.message;
      out.push_back(sensor.channel(name));
    }
    return out;
  }
};

// Amplitude of the f-Hz component of samples[from, to) (1 ms apart), by least squares.
double fitted_amplitude(const std::vector<double>& y, double f_Hz, size_t from, size_t to) {
  double ss = 0, sc = 0, cc = 0, ys = 0, yc = 0;
  for (size_t k = from; k < to; ++k) {
    const double w = 2 * kPi * f_Hz * static_cast<double>(k) * 1e-3, s = std::sin(w), c = std::cos(w);
    ss += s * s;
    sc += s * c;
    cc += c * c;
    ys += y[k] * s;
    yc += y[k] * c;
  }
  const double det = ss * cc - sc * sc;
  return std::hypot((ys * cc - yc * sc) / det, (yc * ss - ys * sc) / det);
}

TEST_F(DynamicPlugin, SkinAccelerationOfARipplePassingUnderThePad) {
  // A = 1 µm, λ = 2 mm (3 sub-grid cells, so the whole pad stays pressed and the Winkler
  // approach is constant), V = 0.1 m/s: 50 Hz, analytic amplitude A (2πV/λ)² = 0.0987 m/s²
  const double A = 1e-6, lambda = 0.002, V = 0.1, f = V / lambda;
  const ParamSet params(*lib.descriptor, {{"accelerometer_size_m", 0.0}, {"accel_noise_m_s2", 0.0},
                                          {"stress_rate_noise_Pa_s", 0.0}});
  const std::vector<double> compression = slide(params, V, A, lambda, 1000, "left_skin_compression_true_m");
  const std::vector<double> accel = slide(params, V, A, lambda, 1000, "left_skin_accel_true_m_s2");
  ASSERT_EQ(accel.size(), 1000u);
  // the compression under the accelerometer's cell is the ripple (plus the approach)
  EXPECT_NEAR(fitted_amplitude(compression, f, 500, 1000), A, 1e-12);
  const double analytic = A * std::pow(2 * kPi * V / lambda, 2);
  const double measured = fitted_amplitude(accel, f, 500, 1000);
  EXPECT_NEAR(measured / analytic, haptex::dynamic::SkinAccelerationChain::gain(f, 5.0, 400.0, 1e-3), 1e-6);
  EXPECT_NEAR(measured / analytic, 1.0, 0.05);
  // the measured channel is the true one plus noise of the declared σ
  const ParamSet noisy(*lib.descriptor, {{"accelerometer_size_m", 0.0}});
  const std::vector<double> measured_accel = slide(noisy, V, A, lambda, 1000, "left_skin_accel_m_s2");
  double sum2 = 0.0;
  for (size_t k = 0; k < accel.size(); ++k) sum2 += std::pow(measured_accel[k] - accel[k], 2);
  EXPECT_NEAR(std::sqrt(sum2 / 1000.0), 0.002, 0.0003);
}

TEST_F(DynamicPlugin, StressRateIsLinearInSlidingSpeed) {
  // λ = 8 mm (12 cells: the pad holds three periods), V = 8 and 16 mm/s: 1 and 2 Hz, far below
  // the film's 32 Hz corner
  const double A = 1e-6, lambda = 0.008;
  const ParamSet params(*lib.descriptor, {{"stress_rate_noise_Pa_s", 0.0}, {"accel_noise_m_s2", 0.0}});
  double rate[2], stress[2];
  for (int i = 0; i < 2; ++i) {
    const double V = 0.008 * (i + 1), f = V / lambda;
    const std::vector<double> s = slide(params, V, A, lambda, 3000, "left_skin_stress_true_Pa");
    const std::vector<double> y = slide(params, V, A, lambda, 3000, "left_stress_rate_true_Pa_s");
    ASSERT_EQ(y.size(), 3000u);
    stress[i] = fitted_amplitude(s, f, 1000, 3000);
    rate[i] = fitted_amplitude(y, f, 1000, 3000);
    // the output is the film stress's rate through the chain: S 2πf times its gain
    EXPECT_NEAR(rate[i] / (stress[i] * 2 * kPi * f),
                haptex::dynamic::StressRateChain::rate_gain(f, 0.005, 1.0, 1e-3), 1e-6);
  }
  // the film sees the same stress ripple at both speeds, so the rate doubles with V
  EXPECT_NEAR(stress[1] / stress[0], 1.0, 1e-9);
  EXPECT_GT(stress[0], 100.0);  // Pa: the ripple loads the film
  EXPECT_NEAR(rate[1] / rate[0], 2.0, 0.01);
}

TEST_F(DynamicPlugin, NoContactReadsNothingAndBadParametersFail) {
  Instance sensor(lib.descriptor, ParamSet(*lib.descriptor, {{"stress_rate_noise_Pa_s", 0.0}, {"accel_noise_m_s2", 0.0}}));
  ASSERT_TRUE(sensor.handle) << sensor.error.message;
  SlidingPad pad(1e-6, 0.002, 1.2);
  pad.view.num_contacts = 0;
  ASSERT_EQ(lib.descriptor->reset(sensor.handle, &pad.view, &sensor.error), HAPTEX_OK);
  for (int k = 0; k < 5; ++k) {
    haptex_sensor_output o{};
    const haptex_sensor_input in = pad.input();
    ASSERT_EQ(lib.descriptor->step(sensor.handle, &in, &o, &sensor.error), HAPTEX_OK);
    EXPECT_EQ(sensor.channel("left_skin_compression_true_m"), 0.0);
    EXPECT_EQ(sensor.channel("left_skin_stress_true_Pa"), 0.0);
    EXPECT_EQ(sensor.channel("left_stress_rate_Pa_s"), 0.0);
    EXPECT_EQ(sensor.channel("right_skin_accel_m_s2"), 0.0);
    EXPECT_EQ(o.num_tactile, 0);
  }
  // a band-pass above the Nyquist frequency of the view's time step fails at reset, naming both
  Instance fast(lib.descriptor, ParamSet(*lib.descriptor, {{"accel_high_cut_Hz", 600.0}}));
  ASSERT_TRUE(fast.handle) << fast.error.message;
  EXPECT_EQ(lib.descriptor->reset(fast.handle, &pad.view, &fast.error), HAPTEX_ERROR);
  EXPECT_NE(std::string(fast.error.message).find("accel_high_cut_Hz"), std::string::npos) << fast.error.message;
  EXPECT_NE(std::string(fast.error.message).find("Nyquist"), std::string::npos) << fast.error.message;
  // an inverted band and a patch off the grid fail at creation
  for (const auto& bad : std::vector<std::map<std::string, double>>{
           {{"accel_low_cut_Hz", 100.0}, {"accel_high_cut_Hz", 50.0}}, {{"stress_rate_u_m", 0.05}}}) {
    Instance broken(lib.descriptor, ParamSet(*lib.descriptor, bad));
    EXPECT_EQ(broken.handle, nullptr);
    EXPECT_NE(std::string(broken.error.message).find(bad.begin()->first), std::string::npos) << broken.error.message;
  }
}

}  // namespace
