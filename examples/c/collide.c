/* A C host in miniature: calibrate a law, run a two-sphere head-on collision
 * with the hosts' leapfrog through dc_law_evaluate, check invalid inputs.
 * Built and run by tests/c_abi.rs; prints "key value" lines it parses. */
#include "demcontact.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

static int expect_error(const char *what, dc_status got, dc_status want, const dc_error *err, const char *name) {
  if (got != want || strstr(err->message, name) == NULL) {
    printf("FAIL %s: status %s, message '%s'\n", what, dc_status_name(got), err->message);
    return 1;
  }
  printf("error_ok %s %s: %s\n", what, dc_status_name(got), err->message);
  return 0;
}

int main(void) {
  dc_error err;
  int failures = 0;
  printf("version %s %u\n", dc_version(), dc_version_number());
  if (dc_version_number() != DC_VERSION_MAJOR * 10000u + DC_VERSION_MINOR * 100u + DC_VERSION_PATCH) {
    printf("FAIL header and library versions differ\n");
    return 1;
  }

  double alpha = 0.0, e_back = 0.0;
  if (dc_calibrate(DC_NORMAL_TSUJI, DC_SEPARATION_FORCE, 0.5, &alpha, &err) != DC_OK) return 1;
  if (dc_restitution(DC_NORMAL_TSUJI, DC_SEPARATION_FORCE, alpha, &e_back, &err) != DC_OK) return 1;
  printf("alpha %.17g\nroundtrip %.17g\n", alpha, e_back);

  dc_law_config cfg;
  dc_law_config_default(&cfg);
  cfg.damping_kind = DC_DAMPING_RESTITUTION;
  cfg.damping_value = 0.5;
  cfg.tangential_model = DC_TANGENTIAL_MINDLIN;
  dc_law *law = NULL;
  if (dc_law_new(&cfg, &law, &err) != DC_OK) {
    printf("FAIL dc_law_new: %s\n", err.message);
    return 1;
  }
  double d = 0.0;
  dc_law_normalised_damping(law, &d, &err);
  printf("law_alpha %.17g\n", d);

  /* Two glass beads, r = 5 mm, E = 5 MPa, nu = 0.45, rho = 2500 kg/m3. */
  const double r = 0.005, rho = 2500.0, pi = 3.14159265358979323846;
  const double m = rho * 4.0 / 3.0 * pi * r * r * r;
  dc_pair pair;
  if (dc_pair_from_spheres(5e6, 0.45, r, m, 5e6, 0.45, r, m, 0.5, &pair, &err) != DC_OK) return 1;
  double dt_max = 0.0;
  dc_law_stable_timestep(law, &pair, 1.0, &dt_max, &err);
  const double dt = dt_max / 200.0;
  printf("dt %.17g\n", dt);

  /* Relative coordinate: gap closes at v0 = 1 m/s. */
  double x = -1e-5, v = 1.0; /* x = overlap, v = overlap rate */
  dc_contact_state state;
  memset(&state, 0, sizeof state);
  double peak = 0.0, min_force = 0.0;
  int touched = 0;
  for (int step = 0; step < 10000000; ++step) {
    dc_contact c = {x, {0.0, 0.0, 1.0}, {0.0, 0.0, -v}, dt};
    dc_force f;
    if (dc_law_evaluate(law, &pair, &c, &state, &f, &err) != DC_OK) {
      printf("FAIL evaluate: %s\n", err.message);
      return 1;
    }
    if (f.flags & DC_FLAG_ENGAGED) touched = 1;
    if (f.normal_force > peak) peak = f.normal_force;
    if (f.normal_force < min_force) min_force = f.normal_force;
    v -= dt * f.normal_force / pair.effective_mass;
    x += dt * v;
    if (touched && x < 0.0) break;
  }
  printf("restitution %.17g\npeak_force %.17g\nmin_force %.17g\n", -v, peak, min_force);

  /* Batch: the same contact 4 times gives 4 identical forces. */
  dc_contact cs[4];
  dc_contact_state ss[4];
  dc_force fs[4];
  memset(ss, 0, sizeof ss);
  for (int i = 0; i < 4; ++i) {
    dc_contact c = {1e-5, {1.0, 0.0, 0.0}, {-0.5, 0.1, 0.0}, dt};
    cs[i] = c;
  }
  size_t done = 99;
  if (dc_law_evaluate_batch(law, 4, &pair, 0, cs, ss, fs, &done, &err) != DC_OK || done != 4) return 1;
  dc_force single;
  dc_contact_state s1;
  memset(&s1, 0, sizeof s1);
  dc_law_evaluate(law, &pair, &cs[0], &s1, &single, &err);
  for (int i = 0; i < 4; ++i)
    if (memcmp(&fs[i].force, &single.force, sizeof single.force) != 0) failures++;
  printf("batch_force %.17g %.17g %.17g\n", fs[0].force[0], fs[0].force[1], fs[0].force[2]);

  /* Invalid inputs: status code and a message naming the parameter. */
  dc_law *bad = NULL;
  cfg.damping_value = 1.5;
  failures += expect_error("restitution", dc_law_new(&cfg, &bad, &err), DC_INVALID_ARGUMENT, &err, "restitution");
  cfg.damping_value = NAN;
  failures += expect_error("nan_restitution", dc_law_new(&cfg, &bad, &err), DC_INVALID_ARGUMENT, &err, "restitution");
  dc_law_config lin;
  dc_law_config_default(&lin);
  lin.normal_model = DC_NORMAL_LINEAR;
  lin.normal_stiffness = -1.0;
  failures += expect_error("stiffness", dc_law_new(&lin, &bad, &err), DC_INVALID_ARGUMENT, &err, "normal_stiffness");
  lin.normal_model = 7;
  failures += expect_error("model", dc_law_new(&lin, &bad, &err), DC_INVALID_ARGUMENT, &err, "normal_model");
  failures += expect_error("null_config", dc_law_new(NULL, &bad, &err), DC_NULL_POINTER, &err, "config");
  if (bad != NULL) failures++;
  dc_contact nan_c = {NAN, {0.0, 0.0, 1.0}, {0.0, 0.0, 0.0}, dt};
  dc_force f;
  failures += expect_error("nan_overlap", dc_law_evaluate(law, &pair, &nan_c, &state, &f, &err), DC_INVALID_ARGUMENT,
                           &err, "overlap");
  failures += expect_error("null_state", dc_law_evaluate(law, &pair, &nan_c, NULL, &f, &err), DC_NULL_POINTER, &err,
                           "state");
  failures += expect_error("calibrate_e0", dc_calibrate(DC_NORMAL_LINEAR, DC_SEPARATION_OVERLAP, 0.0, &d, &err),
                           DC_INVALID_ARGUMENT, &err, "restitution");
  failures += expect_error("pair_poisson", dc_pair_from_spheres(5e6, 0.7, r, m, 5e6, 0.45, r, m, 0.5, &pair, &err),
                           DC_INVALID_ARGUMENT, &err, "poisson_i");
  /* A NULL error pointer is allowed. */
  if (dc_calibrate(DC_NORMAL_LINEAR, DC_SEPARATION_OVERLAP, 2.0, &d, NULL) != DC_INVALID_ARGUMENT) failures++;

  dc_law_free(law);
  dc_law_free(NULL);
  printf("failures %d\n", failures);
  return failures == 0 ? 0 : 1;
}
