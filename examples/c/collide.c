/* A C host in miniature: calibrate a law, run a two-sphere head-on collision
 * with the hosts' leapfrog through dc_law_evaluate, check invalid inputs, and
 * check for every law kind that a refused per-contact call leaves the state
 * as it was. Built and run by tests/c_abi.rs; prints "key value" lines it
 * parses. */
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

/* ---- guards of the per-contact calls, for every law kind ----------------- */

/* The probe contact: overlap, unit normal n = (1, 2, 2)/3, approach at
   0.2 m/s with 0.05 m/s of slip along t = (2, 1, -2)/3, dt = 1e-5 s. */
static dc_contact probe_contact(double overlap) {
  const double n[3] = {1.0 / 3.0, 2.0 / 3.0, 2.0 / 3.0}, t[3] = {2.0 / 3.0, 1.0 / 3.0, -2.0 / 3.0};
  dc_contact c;
  c.overlap = overlap;
  for (int k = 0; k < 3; ++k) {
    c.normal[k] = n[k];
    c.relative_velocity[k] = -0.2 * n[k] + 0.05 * t[k];
  }
  c.dt = 1e-5;
  return c;
}

/* One refused call: DC_INVALID_ARGUMENT, a message naming `name`, the state
   bitwise as it was, the force zeroed. Returns the number of failures. */
static int expect_refused(const char *law_name, const char *what, const dc_law *law, const dc_pair *pair,
                          const dc_contact *c, const dc_contact_state *start, const char *name) {
  dc_contact_state s = *start;
  dc_force f, zero;
  memset(&f, 0x5a, sizeof f);
  memset(&zero, 0, sizeof zero);
  dc_error err;
  const dc_status st = dc_law_evaluate(law, pair, c, &s, &f, &err);
  if (st != DC_INVALID_ARGUMENT || strstr(err.message, name) == NULL || memcmp(&s, start, sizeof s) != 0 ||
      memcmp(&f, &zero, sizeof f) != 0) {
    printf("FAIL guard %s, %s: status %s, message '%s', state %s, force %s\n", law_name, what, dc_status_name(st),
           err.message, memcmp(&s, start, sizeof s) ? "changed" : "kept", memcmp(&f, &zero, sizeof f) ? "not zeroed" : "zeroed");
    return 1;
  }
  return 0;
}

/* All 18 compositions normal model x tangential model x separation (damping
   from e = 0.5, which scales with m*): a contact loaded for 5 steps (engaged,
   with tangential history), then bad inputs to dc_law_evaluate and to
   dc_law_evaluate_batch. Prints guard_laws and guard_cases. */
static int check_guards(const dc_pair *pair) {
  static const char *normal_names[] = {"linear", "hertz", "tsuji"};
  static const char *tangential_names[] = {"frictionless", "linear", "mindlin"};
  static const char *separation_names[] = {"overlap", "force"};
  int failures = 0, laws = 0, cases = 0;
  for (int nm = 0; nm < 3; ++nm)
    for (int tm = 0; tm < 3; ++tm)
      for (int sp = 0; sp < 2; ++sp) {
        char law_name[64];
        snprintf(law_name, sizeof law_name, "%s/%s/%s", normal_names[nm], tangential_names[tm], separation_names[sp]);
        dc_law_config cfg;
        dc_law_config_default(&cfg);
        cfg.normal_model = nm == 0 ? DC_NORMAL_LINEAR : nm == 1 ? DC_NORMAL_HERTZ : DC_NORMAL_TSUJI;
        cfg.tangential_model = tm == 0 ? DC_TANGENTIAL_NONE : tm == 1 ? DC_TANGENTIAL_LINEAR : DC_TANGENTIAL_MINDLIN;
        cfg.separation = sp == 0 ? DC_SEPARATION_OVERLAP : DC_SEPARATION_FORCE;
        cfg.damping_kind = DC_DAMPING_RESTITUTION;
        cfg.damping_value = 0.5;
        cfg.normal_stiffness = nm == 0 ? 1e3 : 0.0;
        cfg.reference_speed = nm == 1 ? 1.0 : 0.0;
        cfg.tangential_stiffness = tm == 1 ? 1e3 : 0.0;
        dc_law *law = NULL;
        dc_error err;
        if (dc_law_new(&cfg, &law, &err) != DC_OK) {
          printf("FAIL guard %s: dc_law_new: %s\n", law_name, err.message);
          failures++;
          continue;
        }
        laws++;
        /* load the contact: overlap 2, 4, ..., 10 um */
        dc_contact_state start;
        memset(&start, 0, sizeof start);
        dc_force f;
        int loaded = 1;
        for (int i = 1; i <= 5; ++i) {
          dc_contact c = probe_contact(2e-6 * i);
          if (dc_law_evaluate(law, pair, &c, &start, &f, &err) != DC_OK || !(f.flags & DC_FLAG_ENGAGED)) loaded = 0;
        }
        const double ft2 = start.tangential_force[0] * start.tangential_force[0] +
                           start.tangential_force[1] * start.tangential_force[1] +
                           start.tangential_force[2] * start.tangential_force[2];
        if (!loaded || (tm != 0 && !(ft2 > 0.0))) {
          printf("FAIL guard %s: the contact did not load (engaged %d, |F_t|^2 %g)\n", law_name, loaded, ft2);
          failures++;
        }
        /* the probe itself is valid and, with friction, changes the state */
        dc_contact ok = probe_contact(1.2e-5);
        dc_contact_state s = start;
        if (dc_law_evaluate(law, pair, &ok, &s, &f, &err) != DC_OK ||
            (tm != 0 && memcmp(&s, &start, sizeof s) == 0)) {
          printf("FAIL guard %s: the valid probe (%s)\n", law_name, err.message);
          failures++;
        }
        const double bad[3] = {NAN, INFINITY, -INFINITY};
        for (int b = 0; b < 3; ++b) {
          char what[64];
          dc_contact c = ok;
          c.overlap = bad[b];
          snprintf(what, sizeof what, "overlap %g", bad[b]);
          failures += expect_refused(law_name, what, law, pair, &c, &start, "overlap");
          c = ok;
          c.dt = bad[b];
          snprintf(what, sizeof what, "dt %g", bad[b]);
          failures += expect_refused(law_name, what, law, pair, &c, &start, "dt");
          for (int k = 0; k < 3; ++k) {
            char name[32];
            c = ok;
            c.relative_velocity[k] = bad[b];
            snprintf(what, sizeof what, "velocity[%d] %g", k, bad[b]);
            snprintf(name, sizeof name, "relative_velocity[%d]", k);
            failures += expect_refused(law_name, what, law, pair, &c, &start, name);
          }
          c = ok;
          c.normal[2] = bad[b];
          snprintf(what, sizeof what, "normal[2] %g", bad[b]);
          failures += expect_refused(law_name, what, law, pair, &c, &start, "normal");
          /* a non-finite pair value: m* (read by every damped law here) and,
             with friction, mu */
          dc_pair p = *pair;
          p.effective_mass = bad[b];
          snprintf(what, sizeof what, "m* %g", bad[b]);
          failures += expect_refused(law_name, what, law, &p, &ok, &start, "effective_mass");
          cases += 7; /* overlap, dt, 3 velocity components, normal, m* */
          if (tm != 0) {
            p = *pair;
            p.friction = bad[b];
            snprintf(what, sizeof what, "mu %g", bad[b]);
            failures += expect_refused(law_name, what, law, &p, &ok, &start, "friction");
            cases++;
          }
          if (nm != 0) {
            p = *pair;
            p.effective_young = bad[b];
            snprintf(what, sizeof what, "E* %g", bad[b]);
            failures += expect_refused(law_name, what, law, &p, &ok, &start, "effective_young");
            cases++;
          }
        }
        dc_contact c = ok;
        c.dt = -1e-6;
        failures += expect_refused(law_name, "dt -1e-6", law, pair, &c, &start, "dt");
        c = ok;
        for (int k = 0; k < 3; ++k) c.normal[k] *= 1.01;
        failures += expect_refused(law_name, "normal x 1.01", law, pair, &c, &start, "normal");
        cases += 2;
        /* batch of 3 from the same state, contact 1 with a NaN velocity:
           contact 0 done as a single call, states 1 and 2 untouched */
        dc_contact cs[3] = {ok, ok, ok};
        cs[1].relative_velocity[0] = NAN;
        dc_contact_state ss[3] = {start, start, start};
        dc_force fs[3];
        size_t done = 99;
        const dc_status st = dc_law_evaluate_batch(law, 3, pair, 0 /* one pair for all */, cs, ss, fs, &done, &err);
        if (st != DC_INVALID_ARGUMENT || done != 1 || strstr(err.message, "contact 1: relative_velocity[0]") == NULL ||
            memcmp(&ss[0], &s, sizeof s) != 0 || memcmp(&ss[1], &start, sizeof start) != 0 ||
            memcmp(&ss[2], &start, sizeof start) != 0) {
          printf("FAIL guard %s, batch: status %s, done %zu, message '%s'\n", law_name, dc_status_name(st), done,
                 err.message);
          failures++;
        }
        cases++;
        dc_law_free(law);
      }
  printf("guard_laws %d\nguard_cases %d\n", laws, cases);
  return failures;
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
  /* pair_per_contact: 0 (one pair for all) or 1; anything else is refused by name */
  if (dc_law_evaluate_batch(law, 4, &pair, 2, cs, ss, fs, &done, &err) != DC_INVALID_ARGUMENT || done != 0 ||
      strstr(err.message, "pair_per_contact = 2") == NULL)
    return 1;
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
  /* A negative friction coefficient is refused where the pair is built. */
  failures += expect_error("pair_friction", dc_pair_from_spheres(5e6, 0.45, r, m, 5e6, 0.45, r, m, -0.5, &pair, &err),
                           DC_INVALID_ARGUMENT, &err, "friction = -0.5");
  failures += expect_error("pair_young", dc_pair_from_spheres(5e6, 0.45, r, m, -5e6, 0.45, r, m, 0.5, &pair, &err),
                           DC_INVALID_ARGUMENT, &err, "young_j");
  failures += check_guards(&pair);
  /* A NULL error pointer is allowed. */
  if (dc_calibrate(DC_NORMAL_LINEAR, DC_SEPARATION_OVERLAP, 2.0, &d, NULL) != DC_INVALID_ARGUMENT) failures++;

  dc_law_free(law);
  dc_law_free(NULL);
  printf("failures %d\n", failures);
  return failures == 0 ? 0 : 1;
}
