/*
 * sea_plugin.c: the MuJoCo actuator plugin "sea_joint.sea", a thin shim over the sea-joint C ABI
 * (sea_joint.h). What it does and why is in docs/mujoco-plugin.md; in short:
 *
 * - An instance drives the actuators that name it (one hinge joint each, gear 1); their joints
 *   are stepped together by one coupled step (sea_coupler_step) with W the block of M^-1 on
 *   their DOFs, as sea_joint.mujoco.SeaActuators does, so the torques are the same bit for bit.
 * - The whole joint state lives in plugin_state: the committed joint states, and a pending area
 *   that `compute` fills from the committed ones (it never advances the joint, so MuJoCo may call
 *   it any number of times); `advance` commits the pending area. plugin_data holds only scratch
 *   (handles whose state is loaded from plugin_state on every compute) and the configuration.
 * - The change of velocity every other force causes over the step is MuJoCo's own: `compute`
 *   re-runs mj_fwdActuation / mj_fwdAcceleration / mj_fwdConstraint with every sea_joint.sea
 *   actuator of this mjData at zero force (a thread-local marks the nested pass), the same
 *   qacc the Python loop gets from its extra mj_forward.
 */

#include <errno.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <mujoco/mujoco.h>

#include "sea_joint.h"

#define SEA_MJ_PLUGIN_NAME "sea_joint.sea"

/* Implemented in Rust (src/lib.rs): the actuator description from the attributes. */
extern int sea_mj_resolve_params(const char* const* keys, const char* const* values, size_t n,
                                 char** toml_out, char* err, size_t err_len);
extern void sea_mj_string_free(char* s);

/* The configuration attributes, in MJCF <config key=... value=.../>. */
static const char* const kAttributes[] = {
    "preset", "toml", "set", "gear_ratio", "spring_stiffness_nm_per_rad", "current_limit_a",
    "lossless", "passive", "seed", "command", "preload",
};
#define SEA_MJ_NATTR ((int)(sizeof(kAttributes) / sizeof(kAttributes[0])))

/* What ctrl means. */
enum { SEA_MJ_CTRL_TORQUE = 0, SEA_MJ_CTRL_POSITION = 1 };

/* plugin_state of an instance of n joints, L = sea_joint_state_len() doubles each:
 *   [0]                   1 when the pending area holds a step computed from the committed
 *                         state (set by compute, cleared by advance), else 0
 *   [1]                   1 once the joints are placed; 0 after a reset, when the committed
 *                         states are not read: the next compute places every joint at its
 *                         hinge's state (as SeaActuators.reset(data) does) and steps from there
 *   [2, 2+n)              the torques of the last compute, N*m (the actuators' actuator_force)
 *   [2+n, 2+n+nL)         committed joint states, joint k at 2+n+kL
 *   [2+n+nL, 2+n+2nL)     pending joint states
 */
#define SEA_MJ_PENDING 0
#define SEA_MJ_PLACED 1
#define SEA_MJ_HEADER 2

/* The mjData whose nested pass (SEA forces at zero) is running on this thread, if any. */
static _Thread_local const mjData* g_nested = NULL;

typedef struct {
  int n;                 /* actuators of this instance */
  int nv;
  size_t len;            /* sea_joint_state_len() */
  int ctrl_mode;
  int preload_gravity;   /* placement: spring carrying qfrc_bias (preload="gravity") */
  uint64_t seed;
  int* actuator;         /* [n] actuator ids, ascending */
  int* out;              /* [n] their force outputs (actuator_outadr) */
  int* ctrl;             /* [n] their controls (actuator_ctrladr) */
  double* saved_force;   /* [nout] actuator_force across the nested pass */
  int* dof;              /* [n] DOF of each actuator's hinge */
  int* qpos;             /* [n] qpos address of each hinge */
  SeaJoint** joints;     /* [n] scratch handles */
  double* held;          /* [n*L] the state each handle holds (valid where held_ok[k]) */
  int* held_ok;          /* [n] */
  SeaCoupler* coupler;
  double* q;             /* [n] */
  double* qd;            /* [n] */
  double* dv;            /* [n] */
  double* tau;           /* [n] */
  double* w;             /* [n*n] */
  double* unit;          /* [n*nv] */
  double* solved;        /* [n*nv] */
} SeaInstance;

/* ------------------------------------------------------------------ configuration */

static const char* attr(const mjModel* m, int instance, const char* key) {
  const char* v = mj_getPluginConfig(m, instance, key);
  return (v && v[0]) ? v : NULL;
}

/* Parses seed and command; on error writes a message naming the attribute and returns -1. */
static int parse_scalars(const mjModel* m, int instance, uint64_t* seed, int* mode,
                         int* preload_gravity, char* err, size_t err_len) {
  const char* s = attr(m, instance, "seed");
  *seed = 0;
  if (s) {
    char* end = NULL;
    errno = 0;
    unsigned long long v = strtoull(s, &end, 10);
    if (errno || end == s || *end != '\0' || s[0] == '-') {
      snprintf(err, err_len,
               SEA_MJ_PLUGIN_NAME ": attribute 'seed' = '%s': expected an integer in "
               "[0, 18446744073709551615]", s);
      return -1;
    }
    *seed = (uint64_t)v;
  }
  const char* c = attr(m, instance, "command");
  *mode = SEA_MJ_CTRL_TORQUE;
  if (c) {
    if (strcmp(c, "torque") == 0) {
      *mode = SEA_MJ_CTRL_TORQUE;
    } else if (strcmp(c, "position") == 0) {
      *mode = SEA_MJ_CTRL_POSITION;
    } else {
      snprintf(err, err_len,
               SEA_MJ_PLUGIN_NAME ": attribute 'command' = '%s': expected 'torque' (ctrl is "
               "the torque on the load, N*m) or 'position' (ctrl is the target angle, rad)", c);
      return -1;
    }
  }
  const char* p = attr(m, instance, "preload");
  *preload_gravity = 0;
  if (p) {
    if (strcmp(p, "gravity") == 0) {
      *preload_gravity = 1;
    } else if (strcmp(p, "none") != 0) {
      snprintf(err, err_len,
               SEA_MJ_PLUGIN_NAME ": attribute 'preload' = '%s': expected 'none' (spring relaxed "
               "when the joints are placed) or 'gravity' (spring carrying qfrc_bias)", p);
      return -1;
    }
  }
  return 0;
}

/* The actuator parameters of an instance (NULL with a message in err on a bad attribute). */
static SeaParams* make_params(const mjModel* m, int instance, char* err, size_t err_len) {
  const char* values[SEA_MJ_NATTR];
  for (int i = 0; i < SEA_MJ_NATTR; i++) {
    values[i] = mj_getPluginConfig(m, instance, kAttributes[i]);
  }
  char* toml = NULL;
  if (sea_mj_resolve_params(kAttributes, values, SEA_MJ_NATTR, &toml, err, err_len) != 0) {
    return NULL;
  }
  SeaParams* params = NULL;
  if (sea_params_from_toml(toml, &params) != SEA_OK) {
    snprintf(err, err_len, SEA_MJ_PLUGIN_NAME ": the resolved actuator does not validate: %s",
             sea_last_error_message());
    params = NULL;
  }
  sea_mj_string_free(toml);
  return params;
}

/* Counts the actuators of `instance` and checks the model around them; on error writes a
 * message and returns -1. With `actuators` 0 only what the compiler has filled in when it asks
 * for nstate (options, joints, DOFs, actuator_plugin) is read; the actuators' own fields
 * (transmission, gear, ranges) are checked with `actuators` 1, in init, which the compiler
 * also runs (its mj_makeData), so a refusal there is a compile error too. */
static int check_model(const mjModel* m, int instance, int actuators, int* n_out, char* err,
                       size_t err_len) {
  if (m->opt.integrator != mjINT_EULER) {
    snprintf(err, err_len,
             SEA_MJ_PLUGIN_NAME ": needs MuJoCo's Euler integrator (<option integrator=\"Euler\"/>):"
             " the coupled step assumes v' = v + dt*a, q' = q + dt*v' with the torque held "
             "over the step");
    return -1;
  }
  int n = 0;
  for (int i = 0; i < m->nactuator; i++) {
    if (m->actuator_plugin[i] != instance) {
      continue;
    }
    n++;
    if (!actuators) {
      continue;
    }
    const char* name = mj_id2name(m, mjOBJ_ACTUATOR, i);
    char label[64];
    if (name) {
      snprintf(label, sizeof label, "actuator '%s'", name);
    } else {
      snprintf(label, sizeof label, "actuator %d", i);
    }
    if (m->actuator_trntype[i] != mjTRN_JOINT ||
        m->jnt_type[m->actuator_trnid[2 * i]] != mjJNT_HINGE) {
      snprintf(err, err_len, SEA_MJ_PLUGIN_NAME ": %s must act on a hinge joint (joint=\"...\")",
               label);
      return -1;
    }
    const mjtNum* gear = m->actuator_gear + 6 * m->actuator_outadr[i];
    if (gear[0] != 1 || gear[1] != 0 || gear[2] != 0 || gear[3] != 0 || gear[4] != 0 ||
        gear[5] != 0) {
      snprintf(err, err_len,
               SEA_MJ_PLUGIN_NAME ": %s: attribute 'gear' must be 1 (the SEA's gearbox is in the "
               "actuator's parameters: 'gear_ratio')", label);
      return -1;
    }
    if (m->actuator_forcelimited[i]) {
      snprintf(err, err_len,
               SEA_MJ_PLUGIN_NAME ": %s: 'forcerange' would clip the coupled torque and break its "
               "energy balance; the SEA limits its own current ('current_limit_a')", label);
      return -1;
    }
    if (m->actuator_actnum[i] != 0 || m->actuator_dyntype[i] != mjDYN_NONE) {
      snprintf(err, err_len,
               SEA_MJ_PLUGIN_NAME ": %s: no activation dynamics (dyntype, actdim) with this plugin",
               label);
      return -1;
    }
    for (int j = 0; j < i; j++) {
      if (m->actuator_plugin[j] >= 0 && m->actuator_trntype[j] == mjTRN_JOINT &&
          m->actuator_trnid[2 * j] == m->actuator_trnid[2 * i] &&
          m->plugin[m->actuator_plugin[j]] == m->plugin[instance]) {
        snprintf(err, err_len,
                 SEA_MJ_PLUGIN_NAME ": %s drives joint '%s', which another sea_joint.sea actuator "
                 "drives already", label,
                 mj_id2name(m, mjOBJ_JOINT, m->actuator_trnid[2 * i]));
        return -1;
      }
    }
  }
  if (n == 0) {
    snprintf(err, err_len, SEA_MJ_PLUGIN_NAME ": plugin instance %d drives no actuator", instance);
    return -1;
  }
  /* With DOF damping, mj_Euler integrates the damping implicitly, (M + dt*D)^-1: the coupling
   * here predicts with M^-1 only. */
  if (!(m->opt.disableflags & mjDSBL_EULERDAMP)) {
    for (int i = 0; i < m->nv; i++) {
      if (m->dof_damping[i] > 0) {
        snprintf(err, err_len,
                 SEA_MJ_PLUGIN_NAME ": DOF %d has damping with Euler's implicit damping on; "
                 "set the joints' damping to 0 or <flag eulerdamp=\"disable\"/>", i);
        return -1;
      }
    }
  }
  *n_out = n;
  return 0;
}

/* Validates everything about an instance; errors go through mju_error, which the MJCF compiler
 * turns into a compile error carrying the message (and the Python bindings into an exception). */
static int validate(const mjModel* m, int instance) {
  char err[1024];
  int n = 0;
  uint64_t seed;
  int mode, preload;
  if (check_model(m, instance, 0, &n, err, sizeof err) != 0 ||
      parse_scalars(m, instance, &seed, &mode, &preload, err, sizeof err) != 0) {
    mju_error("%s", err);
    return -1;
  }
  SeaParams* params = make_params(m, instance, err, sizeof err);
  if (!params) {
    mju_error("%s", err);
    return -1;
  }
  sea_params_free(params);
  return n;
}

/* ------------------------------------------------------------------ instance data */

static void instance_free(SeaInstance* s) {
  if (!s) {
    return;
  }
  if (s->joints) {
    for (int k = 0; k < s->n; k++) {
      sea_joint_free(s->joints[k]);
    }
  }
  sea_coupler_free(s->coupler);
  free(s->actuator);
  free(s->out);
  free(s->ctrl);
  free(s->saved_force);
  free(s->dof);
  free(s->qpos);
  free(s->joints);
  free(s->held);
  free(s->held_ok);
  free(s->q);
  free(s->qd);
  free(s->dv);
  free(s->tau);
  free(s->w);
  free(s->unit);
  free(s->solved);
  free(s);
}

static SeaInstance* instance_new(const mjModel* m, int instance, char* err, size_t err_len) {
  int n = 0;
  SeaInstance* s = NULL;
  SeaParams* params = NULL;
  if (check_model(m, instance, 1, &n, err, err_len) != 0) {
    return NULL;
  }
  s = (SeaInstance*)calloc(1, sizeof *s);
  if (!s) {
    snprintf(err, err_len, SEA_MJ_PLUGIN_NAME ": out of memory");
    return NULL;
  }
  s->n = n;
  s->nv = m->nv;
  s->len = sea_joint_state_len();
  if (parse_scalars(m, instance, &s->seed, &s->ctrl_mode, &s->preload_gravity, err, err_len) != 0) {
    goto fail;
  }
  params = make_params(m, instance, err, err_len);
  if (!params) {
    goto fail;
  }
  size_t nv = (size_t)(m->nv > 0 ? m->nv : 1), nn = (size_t)n;
  s->actuator = (int*)calloc(nn, sizeof(int));
  s->out = (int*)calloc(nn, sizeof(int));
  s->ctrl = (int*)calloc(nn, sizeof(int));
  s->saved_force = (double*)calloc((size_t)(m->nout > 0 ? m->nout : 1), sizeof(double));
  s->dof = (int*)calloc(nn, sizeof(int));
  s->qpos = (int*)calloc(nn, sizeof(int));
  s->joints = (SeaJoint**)calloc(nn, sizeof(SeaJoint*));
  s->held = (double*)calloc(nn * s->len, sizeof(double));
  s->held_ok = (int*)calloc(nn, sizeof(int));
  s->q = (double*)calloc(nn, sizeof(double));
  s->qd = (double*)calloc(nn, sizeof(double));
  s->dv = (double*)calloc(nn, sizeof(double));
  s->tau = (double*)calloc(nn, sizeof(double));
  s->w = (double*)calloc(nn * nn, sizeof(double));
  s->unit = (double*)calloc(nn * nv, sizeof(double));
  s->solved = (double*)calloc(nn * nv, sizeof(double));
  if (!s->actuator || !s->out || !s->ctrl || !s->saved_force || !s->dof || !s->qpos || !s->joints || !s->held || !s->held_ok || !s->q || !s->qd || !s->dv ||
      !s->tau || !s->w || !s->unit || !s->solved) {
    snprintf(err, err_len, SEA_MJ_PLUGIN_NAME ": out of memory");
    goto fail;
  }
  int k = 0;
  for (int i = 0; i < m->nactuator; i++) {
    if (m->actuator_plugin[i] != instance) {
      continue;
    }
    int jnt = m->actuator_trnid[2 * i];
    s->actuator[k] = i;
    s->out[k] = m->actuator_outadr[i];
    s->ctrl[k] = m->actuator_ctrladr[i];
    s->dof[k] = m->jnt_dofadr[jnt];
    s->qpos[k] = m->jnt_qposadr[jnt];
    /* Unit right-hand sides for mj_solveM: row k is e_{dof k}. */
    s->unit[(size_t)k * nv + (size_t)s->dof[k]] = 1.0;
    if (sea_joint_new_with_seed(params, s->seed + (uint64_t)k, &s->joints[k]) != SEA_OK) {
      snprintf(err, err_len, SEA_MJ_PLUGIN_NAME ": %s", sea_last_error_message());
      goto fail;
    }
    k++;
  }
  if (sea_coupler_new(&s->coupler) != SEA_OK) {
    snprintf(err, err_len, SEA_MJ_PLUGIN_NAME ": %s", sea_last_error_message());
    goto fail;
  }
  sea_params_free(params);
  return s;
fail:
  sea_params_free(params);
  instance_free(s);
  return NULL;
}

static mjtNum* state_of(const mjModel* m, mjData* d, int instance) {
  return d->plugin_state + m->plugin_stateadr[instance];
}

/* ------------------------------------------------------------------ callbacks */

static int sea_nstate(const mjModel* m, int instance) {
  int n = validate(m, instance);
  if (n < 0) {
    return 0;
  }
  return SEA_MJ_HEADER + n + 2 * n * (int)sea_joint_state_len();
}

static int sea_init(const mjModel* m, mjData* d, int instance) {
  char err[1024];
  SeaInstance* s = instance_new(m, instance, err, sizeof err);
  if (!s) {
    mju_warning("%s", err);
    return -1;
  }
  d->plugin_data[instance] = (uintptr_t)s;
  return 0;
}

static void sea_destroy(mjData* d, int instance) {
  instance_free((SeaInstance*)d->plugin_data[instance]);
  d->plugin_data[instance] = 0;
}

/* Zeroes the instance's state: nothing pending, joints not placed (the next compute places
 * them at the hinges' state, so a keyframe or a qpos/qvel set after the reset is where they
 * start). */
static void sea_reset(const mjModel* m, mjtNum* state, void* data, int instance) {
  (void)data;
  memset(state, 0, sizeof(mjtNum) * (size_t)m->plugin_statenum[instance]);
}

static void sea_compute(const mjModel* m, mjData* d, int instance, int capability_bit) {
  (void)capability_bit;
  SeaInstance* s = (SeaInstance*)d->plugin_data[instance];
  const int n = s->n;
  if (g_nested == d) {
    /* The nested pass: what every force but the SEAs' does. */
    for (int k = 0; k < n; k++) {
      d->actuator_force[s->out[k]] = 0;
    }
    return;
  }
  const mjtNum dt = m->opt.timestep;
  const size_t len = s->len, nv = (size_t)s->nv;
  mjtNum* state = state_of(m, d, instance);
  mjtNum* committed = state + SEA_MJ_HEADER + n;
  mjtNum* pending = committed + (size_t)n * len;

  /* 1. dv_other = dt * qacc with every sea_joint.sea force at zero. The nested
   * mj_fwdActuation recomputes every force output (the built-in ones to the same values) and
   * zeroes the SEA ones, including those of instances computed earlier in this pass: the
   * outputs are put back as they were before it. */
  const size_t nout = (size_t)m->nout;
  memcpy(s->saved_force, d->actuator_force, sizeof(mjtNum) * nout);
  const mjData* outer = g_nested;
  g_nested = d;
  mj_fwdActuation(m, d);
  mj_fwdAcceleration(m, d);
  mj_fwdConstraint(m, d);
  g_nested = outer;
  memcpy(d->actuator_force, s->saved_force, sizeof(mjtNum) * nout);
  for (int k = 0; k < n; k++) {
    s->q[k] = d->qpos[s->qpos[k]];
    s->qd[k] = d->qvel[s->dof[k]];
    s->dv[k] = dt * d->qacc[s->dof[k]];
  }

  /* 2. W, the block of M^-1 on the SEA DOFs (row-major). */
  mj_solveM(m, d, s->solved, s->unit, n);
  for (int i = 0; i < n; i++) {
    for (int j = 0; j < n; j++) {
      s->w[(size_t)i * n + j] = s->solved[(size_t)i * nv + (size_t)s->dof[j]];
    }
  }

  /* 3. The coupled step of every joint from its committed state (or, not yet placed, from the
   * hinge's state: load at the shifted angle q - dt*qd/2 the coupled step shows it, moving
   * with the link, spring untwisted, command off, noise seeded with seed + k), into the
   * pending area. */
  const int placed = state[SEA_MJ_PLACED] == 1;
  /* As mj_fwdActuation treats its own controls: clamped to ctrlrange (unless clampctrl is
   * disabled), and all taken as 0 if any is bad (NaN, inf or huge: MuJoCo warns,
   * mjWARN_BADCTRL). */
  int bad_ctrl = 0;
  for (int i = 0; i < m->nu; i++) {
    if (mju_isBad(d->ctrl[i])) {
      bad_ctrl = 1;
      break;
    }
  }
  const int clamp = !(m->opt.disableflags & mjDSBL_CLAMPCTRL);
  for (int k = 0; k < n; k++) {
    SeaJoint* j = s->joints[k];
    const int a = s->actuator[k], u = s->ctrl[k];
    mjtNum ctrl = bad_ctrl ? 0 : d->ctrl[u];
    if (clamp && m->actuator_ctrllimited[u]) {
      ctrl = mju_clip(ctrl, m->actuator_ctrlrange[2 * u], m->actuator_ctrlrange[2 * u + 1]);
    }
    SeaStatus st = SEA_OK;
    const mjtNum* from = committed + (size_t)k * len;
    if (placed) {
      /* The handle usually holds this state already (the step it computed last, since
       * committed); restoring only when it does not saves the state's checks. Equal bits give
       * equal steps: set_state replays bit for bit the joint the state was read from. */
      if (!s->held_ok[k] || memcmp(s->held + (size_t)k * len, from, sizeof(mjtNum) * len) != 0) {
        st = sea_joint_set_state(j, from, len);
      }
    } else {
      SeaJointReset at = {0};
      at.load_angle_rad = s->q[k] - 0.5 * dt * s->qd[k];
      at.load_velocity_rad_s = s->qd[k];
      at.deflection_rad = 0;
      at.motor_velocity_rad_s = s->qd[k];
      st = sea_joint_command_off(j);
      if (st == SEA_OK) {
        st = sea_joint_reset(j, &at, true, s->seed + (uint64_t)k);
      }
      if (st == SEA_OK && s->preload_gravity) {
        /* At rest, the spring twisted to carry the hinge's bias force (gravity, at rest). */
        st = sea_joint_reset_holding(j, at.load_angle_rad, d->qfrc_bias[s->dof[k]]);
      }
    }
    s->held_ok[k] = 0; /* stepped below: what it holds is known again after get_state */
    if (st == SEA_OK) {
      st = s->ctrl_mode == SEA_MJ_CTRL_POSITION ? sea_joint_command_position(j, ctrl, 0, 0)
                                                : sea_joint_command_torque(j, ctrl);
    }
    if (st != SEA_OK) {
      mju_error(SEA_MJ_PLUGIN_NAME ": actuator %d: %s", a, sea_last_error_message());
      return;
    }
  }
  if (sea_coupler_step(s->coupler, s->joints, (size_t)n, dt, 1, s->q, s->qd, s->w, s->dv,
                       s->tau) != SEA_OK) {
    mju_error(SEA_MJ_PLUGIN_NAME ": coupled step: %s", sea_last_error_message());
    return;
  }
  for (int k = 0; k < n; k++) {
    if (sea_joint_get_state(s->joints[k], pending + (size_t)k * len, len) != SEA_OK) {
      mju_error(SEA_MJ_PLUGIN_NAME ": %s", sea_last_error_message());
      return;
    }
    memcpy(s->held + (size_t)k * len, pending + (size_t)k * len, sizeof(mjtNum) * len);
    s->held_ok[k] = 1;
    state[SEA_MJ_HEADER + k] = s->tau[k];
    d->actuator_force[s->out[k]] = s->tau[k];
  }
  state[SEA_MJ_PENDING] = 1;
}

static void sea_advance(const mjModel* m, mjData* d, int instance) {
  SeaInstance* s = (SeaInstance*)d->plugin_data[instance];
  mjtNum* state = state_of(m, d, instance);
  if (state[SEA_MJ_PENDING] != 1) {
    return; /* nothing computed since the last commit */
  }
  const size_t block = (size_t)s->n * s->len;
  mjtNum* committed = state + SEA_MJ_HEADER + s->n;
  memcpy(committed, committed + block, sizeof(mjtNum) * block);
  state[SEA_MJ_PENDING] = 0;
  state[SEA_MJ_PLACED] = 1;
}

/* ------------------------------------------------------------------ registration */

static int g_slot = -1;

int sea_mj_register(int32_t* out_slot) {
  if (g_slot < 0) {
    /* Another copy of this library (a debug and a release build, say) may have registered the
     * name already: MuJoCo refuses a second plugin of one name that is not identical (its
     * callbacks are other functions) with an error, raised here inside dlopen. Use the
     * registered one. (Loading two copies is tested to work.) */
    int slot = -1;
    if (mjp_getPlugin(SEA_MJ_PLUGIN_NAME, &slot) != NULL) {
      g_slot = slot;
    }
  }
  if (g_slot < 0) {
    mjpPlugin plugin;
    mjp_defaultPlugin(&plugin);
    plugin.name = SEA_MJ_PLUGIN_NAME;
    plugin.capabilityflags |= mjPLUGIN_ACTUATOR;
    plugin.nattribute = SEA_MJ_NATTR;
    plugin.attributes = kAttributes;
    plugin.nstate = sea_nstate;
    plugin.init = sea_init;
    plugin.destroy = sea_destroy;
    plugin.reset = sea_reset;
    plugin.compute = sea_compute;
    plugin.advance = sea_advance;
    g_slot = mjp_registerPlugin(&plugin);
  }
  if (out_slot) {
    *out_slot = g_slot;
  }
  return g_slot < 0 ? -1 : 0;
}

mjPLUGIN_LIB_INIT(sea_joint_mujoco) { sea_mj_register(NULL); }
