/*
 * C test of libsea_joint, compiled with the system C compiler against include/sea_joint.h and
 * run by `cargo test -p sea-joint-capi --test c_api` (tests/c_api.rs).
 *
 * It checks by itself: presets and TOML, error statuses and messages, state and clone replay,
 * energy conservation of the coupled step on a free hinge, the SeaCoupler against the one-shot
 * coupled step, and NULL / bad arguments. For the bit-for-bit comparison with the Rust SeaJoint
 * it prints the torques of fixed runs as the hex of their IEEE-754 bits, one per line:
 *
 *   torque <run> <step> <16 hex digits>      runs: seed7, seed8, reset7
 *   coupled <step> <hex joint 0> <hex joint 1>
 *
 * and tests/c_api.rs repeats the same runs in Rust and compares. Exit status 0 if every check
 * passed.
 */
#include "sea_joint.h"

#include <inttypes.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static int checks = 0;
static int failures = 0;

#define CHECK(cond)                                                                        \
    do {                                                                                   \
        checks++;                                                                          \
        if (!(cond)) {                                                                     \
            failures++;                                                                    \
            fprintf(stderr, "FAIL %s:%d: %s (last error: \"%s\")\n", __FILE__, __LINE__,   \
                    #cond, sea_last_error_message());                                      \
        }                                                                                  \
    } while (0)

#define CHECK_STATUS(call, want)                                                           \
    do {                                                                                   \
        SeaStatus got_ = (call);                                                           \
        checks++;                                                                          \
        if (got_ != (want)) {                                                              \
            failures++;                                                                    \
            fprintf(stderr, "FAIL %s:%d: %s returned %s, expected %s (last error: \"%s\")\n", \
                    __FILE__, __LINE__, #call, sea_status_name(got_), sea_status_name(want),  \
                    sea_last_error_message());                                             \
        }                                                                                  \
    } while (0)

#define CHECK_OK(call) CHECK_STATUS(call, SEA_OK)

#define DT 1e-3
#define RUN_STEPS 2000
#define REPLAY_STEPS 500

static uint64_t bits(double x) {
    uint64_t u;
    memcpy(&u, &x, sizeof u);
    return u;
}

/* The prescribed load motion of the bit-for-bit runs; tests/c_api.rs has the same formula. */
static void load_motion(int i, double *q, double *qd) {
    double t = (double)i * DT;
    *q = 0.2 * t * (1.0 - 0.5 * t);
    *qd = 0.2 * (1.0 - t);
}

/* Steps `j` along the load motion for steps [from, to), storing the torques in `out`. */
static void run(SeaJoint *j, int from, int to, double *out) {
    for (int i = from; i < to; i++) {
        double q, qd, tau = NAN;
        load_motion(i, &q, &qd);
        CHECK_OK(sea_joint_step(j, DT, q, qd, &tau));
        out[i - from] = tau;
    }
}

static void print_run(const char *name, const double *tau, int n) {
    for (int i = 0; i < n; i++) {
        printf("torque %s %d %016" PRIx64 "\n", name, i, bits(tau[i]));
    }
}

static int same_bits(const double *a, const double *b, int n) {
    for (int i = 0; i < n; i++) {
        if (bits(a[i]) != bits(b[i])) {
            fprintf(stderr, "  first difference at %d: %a vs %a\n", i, a[i], b[i]);
            return 0;
        }
    }
    return 1;
}

static SeaParams *preset(void) {
    SeaParams *p = NULL;
    CHECK_OK(sea_params_preset("williamson1995", &p));
    CHECK(p != NULL);
    return p;
}

static char *toml_of(const SeaParams *p) {
    size_t needed = 0;
    CHECK_STATUS(sea_params_to_toml(p, NULL, 0, &needed), SEA_ERR_BUFFER_TOO_SMALL);
    CHECK(needed > 1);
    char *buf = malloc(needed);
    if (!buf) abort();
    CHECK_STATUS(sea_params_to_toml(p, buf, needed - 1, NULL), SEA_ERR_BUFFER_TOO_SMALL);
    CHECK_OK(sea_params_to_toml(p, buf, needed, NULL));
    CHECK(strlen(buf) + 1 == needed);
    return buf;
}

static void test_params(void) {
    CHECK(strlen(sea_version()) > 0);
    CHECK(sea_preset_count() >= 1);
    CHECK(strcmp(sea_preset_name(0), "williamson1995") == 0);
    CHECK(sea_preset_name(sea_preset_count()) == NULL);

    SeaParams *p = preset();
    char *text = toml_of(p);
    CHECK(strstr(text, "williamson1995") != NULL);
    CHECK(strstr(text, "rated_output_torque_nm") != NULL);

    /* TOML round trip. */
    SeaParams *back = NULL;
    CHECK_OK(sea_params_from_toml(text, &back));
    char *again = toml_of(back);
    CHECK(strcmp(text, again) == 0);

    /* A bad preset name: an error naming it, and the known ones. */
    SeaParams *bad = (SeaParams *)&bad; /* must be overwritten with NULL */
    CHECK_STATUS(sea_params_preset("no_such_actuator", &bad), SEA_ERR_PARAM);
    CHECK(bad == NULL);
    CHECK(strstr(sea_last_error_message(), "no_such_actuator") != NULL);
    CHECK(strstr(sea_last_error_message(), "williamson1995") != NULL);

    /* The copy API: size query, short buffer, copy; none of them clears the message. */
    size_t needed = 0;
    CHECK_STATUS(sea_last_error_copy(NULL, 0, &needed), SEA_ERR_BUFFER_TOO_SMALL);
    CHECK(needed == strlen(sea_last_error_message()) + 1);
    char small[4] = "xyz";
    CHECK_STATUS(sea_last_error_copy(small, sizeof small, NULL), SEA_ERR_BUFFER_TOO_SMALL);
    CHECK(strcmp(small, "xyz") == 0);
    char *copy = malloc(needed);
    if (!copy) abort();
    CHECK_OK(sea_last_error_copy(copy, needed, NULL));
    CHECK(strcmp(copy, sea_last_error_message()) == 0);
    CHECK(strstr(copy, "no_such_actuator") != NULL);
    free(copy);

    /* TOML that does not parse. */
    CHECK_STATUS(sea_params_from_toml("this is = = not toml", &bad), SEA_ERR_PARAM);
    CHECK(bad == NULL);
    CHECK(strstr(sea_last_error_message(), "TOML") != NULL);

    /* TOML with a value out of range: the message names the field. */
    const char *key = "rated_output_torque_nm = ";
    char *at = strstr(text, key);
    CHECK(at != NULL);
    if (at) {
        char *eol = strchr(at, '\n');
        size_t head = (size_t)(at - text) + strlen(key);
        char *edited = malloc(strlen(text) + 16);
        if (!edited) abort();
        memcpy(edited, text, head);
        strcpy(edited + head, "-1.0");
        strcat(edited, eol ? eol : "");
        CHECK_STATUS(sea_params_from_toml(edited, &bad), SEA_ERR_PARAM);
        CHECK(bad == NULL);
        CHECK(strstr(sea_last_error_message(), "rated_output_torque_nm") != NULL);
        free(edited);
    }

    /* A success clears the message. */
    SeaParams *lossless = NULL;
    CHECK_OK(sea_params_without_losses(p, &lossless));
    CHECK(strcmp(sea_last_error_message(), "") == 0);
    char *lossless_text = toml_of(lossless);
    CHECK(strcmp(lossless_text, text) != 0);

    free(text);
    free(again);
    free(lossless_text);
    sea_params_free(back);
    sea_params_free(lossless);
    sea_params_free(p);
    sea_params_free(NULL);
}

/* The bit-for-bit runs (printed for tests/c_api.rs), the seeds, state and clone replay. */
static void test_replay(void) {
    static double seed7[RUN_STEPS], seed8[RUN_STEPS], reset7[RUN_STEPS];
    SeaParams *p = preset();
    SeaJoint *a = NULL, *b = NULL;
    CHECK_OK(sea_joint_new_with_seed(p, 7, &a));
    CHECK_OK(sea_joint_new_with_seed(p, 8, &b));
    CHECK_OK(sea_joint_command_torque(a, 0.5));
    CHECK_OK(sea_joint_command_torque(b, 0.5));
    run(a, 0, RUN_STEPS, seed7);
    run(b, 0, RUN_STEPS, seed8);
    print_run("seed7", seed7, RUN_STEPS);
    print_run("seed8", seed8, RUN_STEPS);
    int differ = 0;
    for (int i = 0; i < RUN_STEPS; i++) differ += bits(seed7[i]) != bits(seed8[i]);
    CHECK(differ > 0); /* the preset's sensors are noisy: another seed, other torques */
    fprintf(stderr, "seed 7 and 8 differ at %d of %d steps\n", differ, RUN_STEPS);

    uint64_t seed = 0;
    CHECK_OK(sea_joint_seed(a, &seed));
    CHECK(seed == 7);

    SeaTelemetry t;
    CHECK_OK(sea_joint_telemetry(a, &t));
    CHECK(fabs(t.time_s - RUN_STEPS * DT) < 1e-9);
    CHECK(t.ticks >= RUN_STEPS - 1 && t.ticks <= RUN_STEPS + 1);
    CHECK(t.seed == 7);
    CHECK(t.electrical_input_j > 0.0);
    CHECK(t.peak_gearbox_torque_nm > 0.0);
    CHECK(t.stored_energy_j >= 0.0);
    CHECK(fabs(t.load_torque_nm) < 10.0);

    /* Reset with a new seed: the joint restarts, its seed replaced. */
    SeaJointReset zero = {0.0, 0.0, 0.0, 0.0};
    CHECK_OK(sea_joint_reset(b, &zero, true, 7));
    CHECK_OK(sea_joint_seed(b, &seed));
    CHECK(seed == 7);
    CHECK_OK(sea_joint_telemetry(b, &t));
    CHECK(t.time_s == 0.0 && t.ticks == 0);
    run(b, 0, RUN_STEPS, reset7);
    print_run("reset7", reset7, RUN_STEPS);

    /* State: save, run, restore, run again: the same bits. */
    size_t n = sea_joint_state_len();
    CHECK(n > 0);
    double *state = calloc(n, sizeof *state);
    static double first[REPLAY_STEPS], second[REPLAY_STEPS];
    SeaJoint *s = NULL;
    CHECK_OK(sea_joint_new_with_seed(p, 3, &s));
    CHECK_OK(sea_joint_command_torque(s, 0.5));
    run(s, 0, REPLAY_STEPS, first);
    CHECK_STATUS(sea_joint_get_state(s, state, n - 1), SEA_ERR_BUFFER_TOO_SMALL);
    CHECK_OK(sea_joint_get_state(s, state, n));
    run(s, REPLAY_STEPS, 2 * REPLAY_STEPS, first);
    CHECK_OK(sea_joint_set_state(s, state, n));
    run(s, REPLAY_STEPS, 2 * REPLAY_STEPS, second);
    CHECK(same_bits(first, second, REPLAY_STEPS));

    /* ... also into another joint of the same parameters. */
    SeaJoint *other = NULL;
    CHECK_OK(sea_joint_new_with_seed(p, 99, &other));
    CHECK_OK(sea_joint_set_state(other, state, n));
    CHECK_OK(sea_joint_command_torque(other, 0.5));
    run(other, REPLAY_STEPS, 2 * REPLAY_STEPS, second);
    CHECK(same_bits(first, second, REPLAY_STEPS));

    /* A state is refused by a joint of other parameters, with a wrong length, or NULL. */
    SeaParams *lossless = NULL;
    SeaJoint *l = NULL;
    CHECK_OK(sea_params_without_losses(p, &lossless));
    CHECK_OK(sea_joint_new(lossless, &l));
    CHECK_STATUS(sea_joint_set_state(l, state, n), SEA_ERR_STATE);
    CHECK(strlen(sea_last_error_message()) > 0);
    CHECK_STATUS(sea_joint_set_state(s, state, n - 1), SEA_ERR_STATE);
    CHECK_STATUS(sea_joint_set_state(s, NULL, n), SEA_ERR_NULL);
    CHECK_STATUS(sea_joint_get_state(s, NULL, n), SEA_ERR_NULL);
    state[0] = 12345.0; /* not a joint state's header */
    CHECK_STATUS(sea_joint_set_state(s, state, n), SEA_ERR_STATE);

    /* Clone: the copy replays the original. */
    SeaJoint *c = NULL;
    CHECK_OK(sea_joint_new_with_seed(p, 4, &c));
    CHECK_OK(sea_joint_command_torque(c, 0.5));
    run(c, 0, REPLAY_STEPS, first);
    SeaJoint *copy = NULL;
    CHECK_OK(sea_joint_clone(c, &copy));
    run(c, REPLAY_STEPS, 2 * REPLAY_STEPS, first);
    run(copy, REPLAY_STEPS, 2 * REPLAY_STEPS, second);
    CHECK(same_bits(first, second, REPLAY_STEPS));

    free(state);
    sea_joint_free(a);
    sea_joint_free(b);
    sea_joint_free(s);
    sea_joint_free(other);
    sea_joint_free(l);
    sea_joint_free(c);
    sea_joint_free(copy);
    sea_params_free(lossless);
    sea_params_free(p);
}

/* Joints 0 and 1 of the coupled run: seeds 11 and 12, a torque and an impedance command. */
static void coupled_pair(SeaParams *p, SeaJoint **j) {
    CHECK_OK(sea_joint_new_with_seed(p, 11, &j[0]));
    CHECK_OK(sea_joint_new_with_seed(p, 12, &j[1]));
    CHECK_OK(sea_joint_command_torque(j[0], 0.3));
    SeaCommand imp;
    memset(&imp, 0, sizeof imp);
    imp.kind = SEA_COMMAND_IMPEDANCE;
    imp.stiffness_nm_per_rad = 5.0;
    imp.damping_nm_s_per_rad = 0.1;
    imp.equilibrium_rad = 0.05;
    CHECK_OK(sea_joint_set_command(j[1], &imp));
    SeaCommand back;
    CHECK_OK(sea_joint_get_command(j[1], &back));
    CHECK(back.kind == SEA_COMMAND_IMPEDANCE && back.stiffness_nm_per_rad == 5.0);
}

/* Two joints on one body through a fixed inverse mass, stepped through a SeaCoupler (printed
 * for tests/c_api.rs), and a second pair through the one-shot sea_coupled_step, which must give
 * the same bits. */
static void test_coupled_n(void) {
    SeaParams *p = preset();
    SeaJoint *j[2] = {NULL, NULL};
    SeaJoint *k[2] = {NULL, NULL};
    coupled_pair(p, j);
    coupled_pair(p, k);
    SeaCoupler *coupler = NULL;
    CHECK_OK(sea_coupler_new(&coupler));
    CHECK(coupler != NULL);

    const double w[4] = {2.0, 0.5, 0.5, 3.0};
    const double dv[2] = {1e-4, -2e-4};
    int same = 1;
    for (int i = 0; i < REPLAY_STEPS; i++) {
        double t = (double)i * DT;
        double q[2] = {0.1 * t, -0.2 * t};
        double qd[2] = {0.1, -0.2};
        double tau[2] = {NAN, NAN};
        double once[2] = {NAN, NAN};
        CHECK_OK(sea_coupler_step(coupler, j, 2, DT, 1, q, qd, w, dv, tau));
        CHECK_OK(sea_coupled_step(k, 2, DT, 1, q, qd, w, dv, once));
        same = same && same_bits(tau, once, 2);
        printf("coupled %d %016" PRIx64 " %016" PRIx64 "\n", i, bits(tau[0]), bits(tau[1]));
    }
    CHECK(same);

    /* The detailed forms report the solve, the same way. */
    SeaCoupledOutput out[2], out_once[2];
    SeaCoupledReport report, report_once;
    double q[2] = {0.0, 0.0}, qd[2] = {0.0, 0.0};
    CHECK_OK(sea_coupler_step_detailed(coupler, j, 2, DT, 1, q, qd, w, dv, out, &report));
    CHECK_OK(sea_coupled_step_detailed(k, 2, DT, 1, q, qd, w, dv, out_once, &report_once));
    CHECK(report.predicted && !report.unconverged && report.iterations >= 1);
    CHECK(report.iterations == report_once.iterations);
    CHECK(isfinite(out[0].torque_nm) && isfinite(out[1].own_dv_rad_s));
    CHECK(memcmp(out, out_once, sizeof out) == 0);
    CHECK_OK(sea_coupler_step_detailed(coupler, j, 2, DT, 1, q, qd, w, dv, out, NULL));
    CHECK_OK(sea_coupled_step_detailed(k, 2, DT, 1, q, qd, w, dv, out, NULL));

    /* Bad arguments: nothing is stepped. */
    SeaTelemetry before, after;
    CHECK_OK(sea_joint_telemetry(j[0], &before));
    SeaJoint *dup[2] = {j[0], j[0]};
    SeaJoint *with_null[2] = {j[0], NULL};
    double tau[2];
    CHECK_STATUS(sea_coupled_step(dup, 2, DT, 1, q, qd, w, dv, tau), SEA_ERR_INVALID_ARGUMENT);
    CHECK(strstr(sea_last_error_message(), "twice") != NULL);
    CHECK_STATUS(sea_coupled_step(with_null, 2, DT, 1, q, qd, w, dv, tau), SEA_ERR_NULL);
    CHECK(strstr(sea_last_error_message(), "joints[1]") != NULL);
    CHECK_STATUS(sea_coupled_step(j, 0, DT, 1, q, qd, w, dv, tau), SEA_ERR_INVALID_ARGUMENT);
    CHECK_STATUS(sea_coupled_step(j, 2, 0.0, 1, q, qd, w, dv, tau), SEA_ERR_INVALID_ARGUMENT);
    CHECK_STATUS(sea_coupled_step(j, 2, DT, 0, q, qd, w, dv, tau), SEA_ERR_INVALID_ARGUMENT);
    CHECK_STATUS(sea_coupled_step(NULL, 2, DT, 1, q, qd, w, dv, tau), SEA_ERR_NULL);
    CHECK_STATUS(sea_coupled_step(j, 2, DT, 1, q, qd, NULL, dv, tau), SEA_ERR_NULL);
    CHECK(strstr(sea_last_error_message(), "inverse_mass") != NULL);
    CHECK_STATUS(sea_coupled_step(j, 2, DT, 1, q, qd, w, dv, NULL), SEA_ERR_NULL);
    double bad_w[4] = {2.0, NAN, 0.5, 3.0};
    CHECK_STATUS(sea_coupled_step(j, 2, DT, 1, q, qd, bad_w, dv, tau), SEA_ERR_INVALID_ARGUMENT);
    double bad_q[2] = {INFINITY, 0.0};
    CHECK_STATUS(sea_coupled_step(j, 2, DT, 1, bad_q, qd, w, dv, tau), SEA_ERR_INVALID_ARGUMENT);
    CHECK_STATUS(sea_coupler_step(NULL, j, 2, DT, 1, q, qd, w, dv, tau), SEA_ERR_NULL);
    CHECK(strstr(sea_last_error_message(), "coupler") != NULL);
    CHECK_STATUS(sea_coupler_step(coupler, dup, 2, DT, 1, q, qd, w, dv, tau),
                 SEA_ERR_INVALID_ARGUMENT);
    CHECK(strstr(sea_last_error_message(), "twice") != NULL);
    CHECK_STATUS(sea_coupler_step(coupler, with_null, 2, DT, 1, q, qd, w, dv, tau), SEA_ERR_NULL);
    CHECK_STATUS(sea_coupler_step(coupler, j, 0, DT, 1, q, qd, w, dv, tau),
                 SEA_ERR_INVALID_ARGUMENT);
    CHECK_STATUS(sea_coupler_step(coupler, j, 2, DT, 1, bad_q, qd, w, dv, tau),
                 SEA_ERR_INVALID_ARGUMENT);
    CHECK_STATUS(sea_coupler_step_detailed(coupler, j, 2, DT, 1, q, qd, bad_w, dv, out, NULL),
                 SEA_ERR_INVALID_ARGUMENT);
    CHECK_STATUS(sea_coupler_step_detailed(coupler, j, 2, DT, 1, q, qd, w, dv, NULL, NULL),
                 SEA_ERR_NULL);
    CHECK_STATUS(sea_coupler_new(NULL), SEA_ERR_NULL);
    CHECK_OK(sea_joint_telemetry(j[0], &after));
    CHECK(after.ticks == before.ticks && after.time_s == before.time_s);

    sea_coupler_free(coupler);
    sea_coupler_free(NULL);
    sea_joint_free(j[0]);
    sea_joint_free(j[1]);
    sea_joint_free(k[0]);
    sea_joint_free(k[1]);
    sea_params_free(p);
}

/* A lossless, passive joint on a free hinge the C side integrates itself (symplectic Euler,
 * substeps 1): link kinetic energy plus the joint's stored energy stays constant. */
static void test_energy(void) {
    SeaParams *p = preset(), *lossless = NULL, *passive = NULL;
    CHECK_OK(sea_params_without_losses(p, &lossless));
    CHECK_OK(sea_params_passive(lossless, &passive));
    SeaJoint *j = NULL;
    CHECK_OK(sea_joint_new(passive, &j));
    const double inertia = 0.05; /* kg m^2 */
    double q = 0.0, v = 1.0;     /* rad, rad/s */
    /* The coupled step shows the joint the shifted angle q - h*v/2 (h = dt/substeps); start
     * the joint there, so that its stored energy at time 0 is that of the first step. */
    SeaJointReset start = {q - 0.5 * DT * v, v, 0.05, 0.0};
    CHECK_OK(sea_joint_reset(j, &start, false, 0));
    SeaTelemetry t;
    CHECK_OK(sea_joint_telemetry(j, &t));
    const double e0 = 0.5 * inertia * v * v + t.stored_energy_j;
    double worst = 0.0, min_v = v, max_v = v, max_spring = 0.0;
    const int steps = 10000; /* 10 s at 1 ms */
    for (int i = 0; i < steps; i++) {
        SeaCoupledOutput out;
        CHECK_OK(sea_joint_step_coupled(j, DT, 1, q, v, 1.0 / inertia, 0.0, &out));
        v += DT * out.torque_nm / inertia;
        q += DT * v;
        CHECK_OK(sea_joint_telemetry(j, &t));
        double e = 0.5 * inertia * v * v + t.stored_energy_j;
        double drift = fabs(e - e0) / e0;
        if (drift > worst) worst = drift;
        if (v < min_v) min_v = v;
        if (v > max_v) max_v = v;
        if (t.spring_energy_j > max_spring) max_spring = t.spring_energy_j;
    }
    fprintf(stderr, "free hinge: E0 %.6g J, worst relative drift %.3e over %d steps, v in [%.3f, %.3f]\n",
            e0, worst, steps, min_v, max_v);
    CHECK(worst < 1e-6);
    CHECK(max_v - min_v > 0.1);         /* the link really swung */
    CHECK(max_spring > 0.05 * e0);      /* through the spring */
    CHECK(t.unresolved_events == 0);

    sea_joint_free(j);
    sea_params_free(passive);
    sea_params_free(lossless);
    sea_params_free(p);
}

/* NULL pointers and bad values: error statuses, never a crash. */
static void test_bad_arguments(void) {
    SeaParams *p = preset();
    SeaJoint *j = NULL;
    CHECK_OK(sea_joint_new(p, &j));
    double tau = 0.0;

    SeaParams *none = (SeaParams *)&none; /* must be overwritten with NULL */
    CHECK_STATUS(sea_params_preset(NULL, &none), SEA_ERR_NULL);
    CHECK(none == NULL);
    CHECK(strstr(sea_last_error_message(), "name") != NULL);
    CHECK_STATUS(sea_params_preset("williamson1995", NULL), SEA_ERR_NULL);
    CHECK_STATUS(sea_params_from_toml(NULL, &none), SEA_ERR_NULL);
    CHECK_STATUS(sea_params_to_toml(NULL, NULL, 0, NULL), SEA_ERR_NULL);
    CHECK_STATUS(sea_params_without_losses(NULL, &none), SEA_ERR_NULL);
    CHECK_STATUS(sea_params_passive(NULL, &none), SEA_ERR_NULL);
    CHECK_STATUS(sea_params_clone(NULL, &none), SEA_ERR_NULL);
    CHECK(none == NULL);
    const char bad_utf8[] = {'\xff', '\xfe', 0};
    CHECK_STATUS(sea_params_preset(bad_utf8, &none), SEA_ERR_INVALID_ARGUMENT);
    CHECK(strstr(sea_last_error_message(), "UTF-8") != NULL);

    SeaJoint *out = NULL;
    CHECK_STATUS(sea_joint_new(NULL, &out), SEA_ERR_NULL);
    CHECK(out == NULL);
    CHECK_STATUS(sea_joint_new(p, NULL), SEA_ERR_NULL);
    CHECK_STATUS(sea_joint_clone(NULL, &out), SEA_ERR_NULL);

    CHECK_STATUS(sea_joint_step(NULL, DT, 0.0, 0.0, &tau), SEA_ERR_NULL);
    CHECK(strstr(sea_last_error_message(), "joint") != NULL);
    CHECK_STATUS(sea_joint_step(j, DT, 0.0, 0.0, NULL), SEA_ERR_NULL);
    CHECK(strstr(sea_last_error_message(), "torque_out") != NULL);
    CHECK_STATUS(sea_joint_step(j, 0.0, 0.0, 0.0, &tau), SEA_ERR_INVALID_ARGUMENT);
    CHECK_STATUS(sea_joint_step(j, -DT, 0.0, 0.0, &tau), SEA_ERR_INVALID_ARGUMENT);
    CHECK_STATUS(sea_joint_step(j, NAN, 0.0, 0.0, &tau), SEA_ERR_INVALID_ARGUMENT);
    CHECK_STATUS(sea_joint_step(j, DT, NAN, 0.0, &tau), SEA_ERR_INVALID_ARGUMENT);
    CHECK_STATUS(sea_joint_step(j, DT, 0.0, INFINITY, &tau), SEA_ERR_INVALID_ARGUMENT);

    SeaCommand cmd;
    memset(&cmd, 0, sizeof cmd);
    cmd.kind = 99;
    CHECK_STATUS(sea_joint_set_command(j, &cmd), SEA_ERR_INVALID_ARGUMENT);
    CHECK(strstr(sea_last_error_message(), "99") != NULL);
    CHECK_STATUS(sea_joint_set_command(j, NULL), SEA_ERR_NULL);
    CHECK_STATUS(sea_joint_command_torque(j, NAN), SEA_ERR_INVALID_ARGUMENT);
    CHECK_STATUS(sea_joint_command_position(NULL, 0.0, 0.0, 0.0), SEA_ERR_NULL);
    CHECK_STATUS(sea_joint_get_command(j, NULL), SEA_ERR_NULL);

    /* Nothing above advanced the joint. */
    SeaTelemetry t;
    CHECK_OK(sea_joint_telemetry(j, &t));
    CHECK(t.ticks == 0 && t.time_s == 0.0);

    SeaJointReset bad_reset = {0.0, 0.0, NAN, 0.0};
    CHECK_STATUS(sea_joint_reset(j, &bad_reset, false, 0), SEA_ERR_INVALID_ARGUMENT);
    CHECK_STATUS(sea_joint_reset(j, NULL, false, 0), SEA_ERR_NULL);
    CHECK_STATUS(sea_joint_reset_holding(j, 0.0, NAN), SEA_ERR_INVALID_ARGUMENT);
    CHECK_OK(sea_joint_reset_holding(j, 0.3, 1.0));
    CHECK_OK(sea_joint_telemetry(j, &t));
    CHECK(fabs(fabs(t.load_torque_nm) - 1.0) < 1e-9);

    SeaCoupledOutput co;
    CHECK_STATUS(sea_joint_step_coupled(NULL, DT, 1, 0.0, 0.0, 1.0, 0.0, &co), SEA_ERR_NULL);
    CHECK_STATUS(sea_joint_step_coupled(j, DT, 1, 0.0, 0.0, 1.0, 0.0, NULL), SEA_ERR_NULL);
    CHECK_STATUS(sea_joint_step_coupled(j, DT, 0, 0.0, 0.0, 1.0, 0.0, &co), SEA_ERR_INVALID_ARGUMENT);
    CHECK_STATUS(sea_joint_step_coupled(j, DT, 1, 0.0, 0.0, -1.0, 0.0, &co), SEA_ERR_INVALID_ARGUMENT);
    CHECK_STATUS(sea_joint_step_coupled(j, DT, 1, 0.0, 0.0, 1.0, NAN, &co), SEA_ERR_INVALID_ARGUMENT);

    CHECK_STATUS(sea_joint_telemetry(NULL, &t), SEA_ERR_NULL);
    CHECK_STATUS(sea_joint_telemetry(j, NULL), SEA_ERR_NULL);
    CHECK_STATUS(sea_joint_seed(j, NULL), SEA_ERR_NULL);
    CHECK_STATUS(sea_last_error_copy(NULL, 10, NULL), SEA_ERR_NULL);
    CHECK(strcmp(sea_status_name(SEA_ERR_BUFFER_TOO_SMALL), "SEA_ERR_BUFFER_TOO_SMALL") == 0);
    CHECK(strcmp(sea_status_name(1234), "SEA_UNKNOWN_STATUS") == 0);

    sea_joint_free(NULL);
    sea_params_free(NULL);
    sea_joint_free(j);
    sea_params_free(p);
}

int main(void) {
    test_params();
    test_replay();
    test_coupled_n();
    test_energy();
    test_bad_arguments();
    fprintf(stderr, "%d checks, %d failed\n", checks, failures);
    return failures == 0 ? 0 : 1;
}
