// The C++ API in miniature: calibrate, build laws for every model and
// criterion, evaluate contacts on several threads, catch errors.
// Built and run by tests/c_abi.rs; prints "key value" lines it parses.
#include "demcontact.hpp"

#include <cmath>
#include <cstdio>
#include <thread>
#include <vector>

namespace dc = demcontact;

// Head-on collision in normalised units (m* = 1, v0 = 1) with the hosts'
// leapfrog; returns the restitution.
static double collide(const dc::Law &law, const dc_pair &pair, double dt) {
  double x = -0.25 * dt, v = 1.0;
  dc_contact_state s{};
  bool touched = false;
  for (long step = 0; step < 100000000L; ++step) {
    dc_contact c{x, {1.0, 0.0, 0.0}, {-v, 0.0, 0.0}, dt};
    dc_force f = law.evaluate(pair, c, s);
    touched = touched || (f.flags & DC_FLAG_ENGAGED);
    v -= dt * f.normal_force / pair.effective_mass;
    x += dt * v;
    if (touched && (x <= 0.0 || (f.flags & DC_FLAG_RELEASED && v < 0.0))) break;
  }
  return -v;
}

int main() {
  int failures = 0;
  std::printf("version %s\n", dc::version().c_str());
  // k = 4/3 E* sqrt(R*) = 1 and m* = 1: normalised Hertz units.
  dc_pair pair{1.0, 1.0, 0.75, 0.3, 0.0};
  const char *models[] = {"linear", "tsuji"};
  const char *seps[] = {"overlap", "force"};
  for (int mi = 0; mi < 2; ++mi) {
    for (int si = 0; si < 2; ++si) {
      auto model = mi == 0 ? dc::NormalModel::Linear : dc::NormalModel::Tsuji;
      auto sep = si == 0 ? dc::Separation::Overlap : dc::Separation::Force;
      dc::Law law(dc::Config().normal(model).separation(sep).restitution(0.6).normal_stiffness(1.0));
      double e = collide(law, pair, 1e-4);
      std::printf("restitution_%s_%s %.17g\n", models[mi], seps[si], e);
    }
  }

  // Threads share one law; each owns its contact states.
  dc::Law shared(dc::Config().restitution(0.3).mindlin());
  dc_pair fric{1.0, 1.0, 0.75, 0.3, 0.4};
  std::vector<double> results(4, 0.0);
  std::vector<std::thread> pool;
  for (int t = 0; t < 4; ++t) {
    pool.emplace_back([&, t] { results[t] = collide(shared, fric, 1e-4); });
  }
  for (auto &th : pool) th.join();
  for (int t = 1; t < 4; ++t)
    if (results[t] != results[0]) failures++;
  std::printf("threads_restitution %.17g\n", results[0]);

  try {
    dc::Law bad(dc::Config().restitution(-0.2));
    failures++;
  } catch (const dc::Error &e) {
    std::printf("error_ok %d %s\n", e.status(), e.what());
    if (e.status() != DC_INVALID_ARGUMENT) failures++;
  }
  try {
    dc::calibrate(dc::NormalModel::Tsuji, dc::Separation::Force, NAN);
    failures++;
  } catch (const dc::Error &e) {
    std::printf("error_ok %d %s\n", e.status(), e.what());
  }
  dc_contact nan_contact{0.1, {0.0, 0.0, 1.0}, {NAN, 0.0, 0.0}, 1e-3};
  dc_contact_state s{};
  dc_force f;
  dc_error err;
  if (shared.evaluate(pair, nan_contact, s, f, &err) != DC_INVALID_ARGUMENT) failures++;
  std::printf("error_ok noexcept %s\n", err.message);
  std::printf("failures %d\n", failures);
  return failures == 0 ? 0 : 1;
}
