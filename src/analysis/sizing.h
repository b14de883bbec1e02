/* SPDX-License-Identifier: Apache-2.0 */
/* sizing.h — the checks of a slewing bearing over the duty profile, and the choice of one.
 *
 * For a bearing and the ring-load samples of the working cycles, streamed (sl_sizing_stream_*,
 * one pass per cycle, memory independent of the samples):
 *   static safety: min over every sample of C0a / P0 (generic P0) or, where the maker's
 *     limiting load curve is given, of the factor along the load ray to the curve; required:
 *     the duty's application factor;
 *   rating life: the slewing angle q1 rolls the bearing; each cycle's equivalent load is
 *     weighted by rolling distance, Pe = (integral P^p |dtheta| / integral |dtheta|)^(1/p)
 *     with the DG03 dynamic load P; revolutions are integral |dtheta| / 2 pi (the kinematic
 *     rule: an oscillation of range theta is theta/180 revolutions); the cycles of the duty
 *     combine by Palmgren-Miner, L10h = 10^6 (Ca/Pe)^p / (revolutions per hour);
 *     by the duty's life basis: the rating life a1 L10 (rating_label L10, or Ln for a reliability
 *     100 - n above 90 %), Lnm = a1 a_ISO L10 (iso281, a_ISO from the lubricant: a_iso_in_life), or
 *     the maker's service-life curve (the verdict's life; L10 stays in the figures);
 *   oscillations of q1 (rainflow, residue closed as a repeated history) below the critical
 *     angle are counted and given no life: the check small_oscillation fails on them unless
 *     the duty includes periodic full rotations (stated, or of 2 pi in the cycles); the DG03
 *     option's life is the rotating (kinematic) life from theta_e = 180 deg;
 *   fixing bolts: the most loaded bolt of a rigid ring against its permissible force, and
 *     its stress spectrum (EN 1993-1-9 category 50, bolts in tension) for the damage over
 *     the target life;
 *   structural details of the ring (sl_sizing_structure): damage over the target life.
 * Samples where the ring does not turn add no rolling but enter the static and fatigue checks.
 */
#ifndef SL_SIZING_H
#define SL_SIZING_H

#include <stddef.h>

#include "bearing.h"
#include "checks.h"
#include "dutycycle.h"
#include "fatigue.h"
#include "ringload.h"
#include "status.h"
#include "trace.h"
#include "xsum.h"

/* The checks of one candidate: at most SL_SIZING_FIXED_CHECKS of the duty (every kind once, the
 * bolt kinds once per bolt circle) and three per load case (static safety, and the bolt force of
 * each circle): sl_sizing_begin sizes the candidate's array so (sl_sizing_check_cap), at most
 * SL_SIZING_MAX_CHECKS.  Should it ever be full, the sizing fails (sl_sizing_finish), never a silent drop. */
#define SL_SIZING_FIXED_CHECKS 48
#define SL_SIZING_MAX_CHECKS (SL_SIZING_FIXED_CHECKS + 3 * SL_DUTYCYCLE_MAX_LOADCASES)
#define SL_SIZING_MAX_NOTES 16
/* What a design study's variant wants of a candidate's load distribution (sl_sizing_work_t.raceway_want;
 * rigid rings with every sample solved, else every figure): */
#define SL_SIZING_RACEWAY_ALL 0         /* every figure */
#define SL_SIZING_RACEWAY_VERDICT 1     /* whether it passes: a cycle's stream stops at the first sample whose
                                           truncation fails it (the reach only grows), no case check then */
#define SL_SIZING_RACEWAY_SAFETY 2      /* its static safety and whether it passes: once the truncation fails
                                           it, no more edge scans than the pressure needs and no case check */
#define SL_SIZING_RACEWAY_SAFETY_ONLY 3 /* its static safety alone (a bearing the choice cannot fall on): no
                                           case check */
#define SL_STUDY_TRACE_BUCKETS 1 /* a design study's variant draws nothing: its traces keep one bucket */

/* the identifiers of the kinds of check (sl_check_t.id): checks.h */

typedef struct {
    char id[32];            /* the kind of check: SL_CHECK_* */
    char name[112];         /* what is checked */
    double value, limit;    /* the figure and its limit */
    char unit[16];
    double utilisation;     /* demand / capacity, 1 = at the limit */
    int pass;
    char where[160];        /* the governing cycle, phase and time, as text ("" when none) */
    int at_sample;          /* 1: governed by one sample: the fields below hold it */
    size_t cycle, phase;    /* indices into the duty cycle's cycles and that cycle's phases */
    size_t sample;          /* 0-based index of the sample in the cycle's history */
    double time;            /* s, the sample's time */
    char basis[256];        /* the formula or rule (a curve name of 63 and a signal of 15 characters fit) */
    int has_loads;          /* 1: the governing load combination below is known */
    double fa, fr, m;       /* its signed ring load, N, N, N m */
    double factor;          /* the factor the check applies to it (the required safety), 1 if none */
    double ref_fa, ref_m;   /* static checks: the governing reference load on the limit line (the series'
                               combination, or |Fa| + k_R Fr at Fr = 0 for the generic P0), N, N m */
    int has_ray;            /* static safety: 1 when the point below is known */
    double ray_fa, ray_m;   /* the reference load along its ray from the origin to the limit line (the
                               reference load times the static safety over fs), N, N m */
    char source[192];       /* what it comes from: "cycle 'c' / phase, t = ..", "load case 'x'", "spectrum 's' row 2" */
    int cross_check;        /* 1: a labelled cross-check beside the check that decides (the closed-form static
                               safety when the raceway is given, raceway_pass.h): outside the verdict */
    int not_verified;       /* 1: the check could not be made for lack of data (value, limit, utilisation NAN,
                               pass 0; basis names the data the maker must supply): never a pass */
} sl_check_t;

typedef struct {
    double rolling_angle;       /* integral |dq1| over one cycle, rad */
    double revolutions;         /* per cycle */
    double equivalent_load;     /* N, rolling-distance weighted (0 without rolling) */
    double oscillations;        /* full-cycle equivalents of q1 (rainflow) */
    double small_oscillations;  /* of them below the critical angle */
    double full_rotations;      /* of them of a range of a full turn (2 pi) or more */
    double max_oscillation;     /* largest range of q1, rad */
    double mean_oscillation;    /* count-weighted mean range of q1, rad */
    double static_safety;       /* minimum over the cycle */
    size_t static_sample;
    double bolt_force_max;      /* N */
    size_t bolt_sample;
    double bolt_damage;         /* per cycle */
    double slewing_time;        /* s per cycle with the ring turning */
    double l10_hours;           /* basic life if the machine ran only this cycle at its rate */
    double ball_load_turning;   /* largest ball load while the ring turns, N (geometry only) */
    double load_temperature;    /* lubricant temperature at that sample, degC */
    double viscosity_rolling;   /* integral nu |dq1| (mm^2/s rad): nu weighted by rolling */
    size_t static_phase;        /* the governing samples' phases and times (kept while streaming) */
    double static_time;
    double static_m, static_fa; /* the bearing loads at the static minimum, N m and N */
    size_t bolt_phase;
    double bolt_time;
    double bolt_curve_safety;   /* along the load ray to the maker's bolt curve (INFINITY: none) */
    size_t bolt_curve_sample, bolt_curve_phase;
    double bolt_curve_time;
    int in_duty;                /* the cycle is part of the duty (else nothing above is computed) */
    double static_fr;           /* the static minimum's Fr (static_fa above is signed) */
    double static_ref_fa, static_ref_m; /* and its reference load on the limit line */
    double bolt_m, bolt_fa, bolt_fr; /* the ring load at the largest bolt force */
    double bolt_force_min;      /* N, the smallest force in the most loaded bolt (VDI 2230's FA,min) */
    double service_damage;      /* per cycle: sum of the revolutions over the service-curve life at each sample */
    double vdi_damage;          /* per cycle: Miner damage of the bolt stress on VDI 2230's S-N line */
    size_t bolt_fatigue_opened[2]; /* samples whose bolt stress (circle k) came from levels where the face opens
                                      (the flexible rings, raceway_pass.h sl_flexible_fatigue_t) */
    double fr_max;              /* N, the largest |Fr| (the bolts' transverse load, VDI 2230 R12) */
    size_t samples;             /* samples of the cycle */
    size_t lift_off_samples;    /* samples with Fa < 0: the upper carriage lifts off the ring */
    double lift_off_time;       /* s, the first of them */
    size_t lift_off_phase;
    size_t reversed_samples;    /* samples with M > Fa Dpw / 4: one side's load passes to the other contact pair */
    double rule_share;          /* the largest Fr / |Fa| (series with an Fr limit only, else 0) */
    size_t rule_sample, rule_phase;
    double rule_time, rule_fa, rule_fr, rule_m;
    size_t outside_rule_samples;/* samples the series' static rule does not cover: not verified */
    double torque_max;          /* N m, the largest drive torque |Q1 +- friction| (with friction given) */
    double torque_time;
    size_t torque_phase, torque_sample;
    int torque_unknown;         /* a sample without the slew torque Q1 (a measured cycle): no drive torque */
    double gear_time[SL_GEAR_LEVELS]; /* s per cycle with the tangential force per pinion in each level of
                                   the collective (sl_bearing_gear_levels; a step counts at its larger force) */
    double gear_excursions;     /* load cycles per cycle above the normal force: its up-crossings, the cycle
                                   repeated (a force above it throughout counts 1) */
    /* the second bolt circle (sl_bearing_t.bolts2), as the first's bolt_* above */
    double bolt2_force_max, bolt2_force_min; /* N */
    size_t bolt2_sample, bolt2_phase;
    double bolt2_time, bolt2_fa, bolt2_fr, bolt2_m;
    double bolt2_damage, vdi2_damage;   /* per cycle, on the EN 1993-1-9 and VDI 2230 lines */
    sl_trace_t film;            /* columns kappa, h_min (m), Lambda (decimated): with one sample
                                   per bucket every sample; else per bucket the film at its samples
                                   of the smallest and largest speed and ball load, its first and
                                   last; zero where the
                                   ring is at rest; only with a lubricant */
} sl_cycle_sizing_t;

/* The columns of sl_cycle_sizing_t.film. */
enum { SL_FILM_KAPPA = 0, SL_FILM_H_MIN, SL_FILM_LAMBDA, SL_FILM_COLUMNS };

#define SL_LUBE_CURVE_T 41
#define SL_LUBE_CURVE_KAPPA 80
#define SL_LUBE_CURVE_X 4

/* The lubrication figures of a bearing over the duty (lubrication.h). */
typedef struct {
    int present;                /* a lubricant was given */
    double n_effective;         /* r/min: revolutions per hour / slewing hours */
    double nu, nu1, kappa;      /* mm^2/s, mm^2/s, -; nu weighted by rolling over the phases */
    int boundary;               /* kappa < 0.1 */
    double ec, x;               /* e_C and e_C Cu / P (thrust form: / 3 or / 2.5) */
    double x_divisor;           /* the divisor of x: 3 (thrust ball), 2.5 (thrust roller), 1 (radial form) */
    double kappa_clamped;       /* kappa within ISO 281's range [0.1, 4] (sl_lube_kappa_clamp): a_ISO's argument */
    double a_iso_at_kappa;      /* a_ISO at the clamped kappa */
    double ball_load;           /* N: the largest ball load while the ring turns (DG03 App. B) */
    int has_film;               /* the film was computed (needs the geometry and a turning ring) */
    double h_min, lambda_min;   /* film at the effective speed under that load (0 when not computed) */
    double relubrication_hours;
    char relubrication_basis[224];
    double grease_per_interval; /* m^3, from the bearing's free volume (0: not given) */
    /* the curves of the lubrication page and table: nu(T) of the base oil (ASTM D341) at
     * T = 10, 12.5 .. 110 degC, and a_ISO(kappa) (ISO 281) at kappa = 0.1 .. 4 for four x */
    double curve_t[SL_LUBE_CURVE_T], curve_nu[SL_LUBE_CURVE_T];   /* degC, mm^2/s */
    double curve_kappa[SL_LUBE_CURVE_KAPPA];
    double curve_x[SL_LUBE_CURVE_X];
    double curve_a_iso[SL_LUBE_CURVE_X][SL_LUBE_CURVE_KAPPA];
} sl_lube_sizing_t;

/* What the analysis keeps of a candidate while it sizes it, apart from the product that the
 * presenters read (sl_sizing_t without its member work: the checks, notes and figures): how the
 * candidate is to be computed, the state of its caps, and the running figures of sl_sizing_finish
 * that its checks take (the product keeps the checks made of them).  Only src/analysis and the tests read it
 * (tests/test_layers.py fails on a presenter that does). */
typedef struct {
    int study;                   /* a design study's variant (sl_sizing_begin_study): nothing is drawn */
    int raceway_deferred;        /* its <raceway> left out for now: pass is 0 (undecided), may_pass says more */
    int may_pass;                /* deferred: every check the load distribution leaves in the verdict passes */
    int raceway_want;            /* what a study wants of its load distribution (SL_SIZING_RACEWAY_*, run.c) */
    int raceway_partial;         /* the distribution gave less than every figure (raceway_want) */
    size_t check_cap;            /* the checks the array holds: sl_sizing_check_cap of the case */
    int checks_full;             /* a check found the array full (sl_sizing_new_check): the sizing fails */
    int notes_full;              /* a note found the array full (sl_sizing_note): the sizing fails */
    /* the finish's running figures over the spectra's rows and the load cases, which its checks take */
    double loadcase_bolt_max;    /* N, the largest bolt force of a load case times its fstat */
    double loadcase_fr_max;      /* N, the largest |Fr| of a load case (a working load: the slip check R12) */
    double loadcase_bolt_work;   /* N, the largest bolt force of a load case without its fstat (R12's FA,max) */
    double loadcase_bolt2_max, loadcase_bolt2_work; /* the same for the second bolt circle */
    double static_ref_fa, static_ref_m; /* a spectrum row's reference load when it governs the static check */
    size_t bolt_flexible_cycle[2]; /* the cycle whose governing sample gives circle k's largest flexible bolt
                                      force (no spectrum row; sl_sizing_t.bolt_flexible) */
    double rule_share;           /* the largest Fr / |Fa| of the spectra's rows and the load cases (the cycles':
                                    in their records), with its load and source */
    double rule_fa, rule_fr, rule_m;
    char rule_source[192];
    size_t outside_rule_states;  /* spectrum rows and load cases outside the rule */
} sl_sizing_work_t;

/* One candidate's sizing, filled in three steps: sl_sizing_begin (the bearing, its ratings, rule,
 * critical angle, gear levels, the cycle records zeroed), which the streams read and do not
 * write (sl_sizing_stream_t.s is const); the streams, which add only to the cycle records
 * cycle[c] and the raceway's pass; sl_sizing_finish (the duty's figures, the checks, the notes,
 * pass), after which the outputs read it, const. */
typedef struct {
    const sl_bearing_t *bearing;
    sl_bearing_ratings_t ratings;
    size_t n_cycles;
    sl_cycle_sizing_t *cycle;    /* one per cycle of the duty cycle, owned */
    int static_on_curve;         /* the maker's curve (1) or C0a with the generic P0 (0) */
    double static_safety;        /* minimum over all cycles of the duty */
    size_t static_cycle, static_sample;
    double revolutions_per_hour;
    double oscillations_per_hour;  /* full-cycle equivalents of q1 */
    double mean_oscillation;       /* rad, over the duty */
    double equivalent_load;      /* N, over the duty */
    double l10_hours, lnm_hours, a1, a_iso;
    int dg03_capped;             /* the DG03 option's life was capped at the rotating life (theta_e >= 180 deg) */
    double critical_angle;       /* rad, [U]; 0 without the geometry (Z, Dw, alpha unknown) */
    double small_oscillations_per_hour; /* oscillations of q1 below the critical angle, over the duty */
    double full_rotations_per_hour;     /* the periodic full rotations: the duty's stated ones
                                           (duty@full-rotations-per-hour) and the cycles' of 2 pi or more */
    double bolt_force_max;
    double bolt_damage_life;     /* over the target life */
    /* the static limit line of the diagram, divided by the application factor: the maker's
     * curve, or C0a / fs with the generic P0 at Fr = 0 (two points); M in N m, Fa in N */
    size_t n_limit;
    double limit_m[SL_BEARING_MAX_CURVE], limit_fa[SL_BEARING_MAX_CURVE];
    sl_lube_sizing_t lube;
    sl_bearing_rule_t rule;      /* the static rule of the bearing's series (with a maker's curve) */
    double service_hours;        /* life by the service-life curve (life-basis service-curve), h */
    double verdict_hours;        /* the life the verdict takes: service_hours or lnm_hours, by the basis */
    char verdict_label[48];      /* its name for tables: rating_label, or "service life" */
    char rating_label[16];       /* the name of lnm_hours by the duty's life basis and reliability R, failure
                                    probability n = 100 - R: "L10" (rating, a1 = 1), "L5" (rating, a1 L10 at
                                    R = 95 %), "L10m" / "L5m" (iso281: a1 a_ISO L10) */
    int a_iso_in_life;           /* 1: a_ISO enters lnm_hours (life basis iso281); else a_iso is information
                                    (computed from the lubricant, or 1 without one) and lnm_hours = a1 L10 */
    /* the smallest static safety over the static checks in the verdict (static_safety, each load case's
     * loadcase_static_safety, or with <raceway> raceway_pressure; cross-checks and checks not made left
     * out), with the safety that check requires (fs or the case's fstat): what the tables show as s0 min.
     * NAN (id "") when there is none (a distribution left out of a study); INFINITY: no load */
    double static_min;
    double static_min_required;
    char static_min_id[32];      /* its check's SL_CHECK_* */
    char static_min_name[112];   /* its check's name */
    double torque_max;           /* N m, the largest slewing drive torque over the duty */
    int has_turning_torque;      /* 1: torque_max holds the bearing's friction (turning) torque MR, Rothe Erde's,
                                    with the slew torque Q1 (friction= given, every cycle with Q1); 0: not computed */
    double gear_force_max;       /* N per pinion at that torque */
    /* the slew drive's torque collective over the target life (with <gear> and a known torque) */
    int has_gear_collective;
    double gear_edge_force[SL_GEAR_LEVELS + 1];  /* N per pinion, the levels' edges (last INFINITY) */
    double gear_edge_torque[SL_GEAR_LEVELS + 1]; /* N m at the ring, the same edges: F d0 n / 2 */
    double gear_hours[SL_GEAR_LEVELS];           /* h over the target life in each level (cycles and spectra) */
    double gear_hours_total;                     /* h: the sum, the duty's operating time that was counted */
    double gear_cycles_above_normal;             /* load cycles over the target life above the normal force */
    double gear_hours_above_normal;              /* h over the target life above the normal force */
    double gear_force_working;                   /* N per pinion, the largest of the working duty (cycles, spectra) */
    int has_bolt_result;         /* the VDI 2230 figures below were computed (the bolts of a bearing with has_vdi) */
    sl_bolt_result_t bolt;       /* at the largest external load per bolt (R5, R8, R10-R12) */
    double bolt_fa_max;          /* N, that load: the largest bolt load times its required safety */
    double bolt_fr;              /* N, the Fr of the slip check (the working load: S_G is its safety) */
    double bolt_torque;          /* N m, the turning torque of the slip check (the working load) */
    /* the second bolt circle (bearing bolts2): its checks' ids end in "_" and its ring */
    double bolt2_force_max, bolt2_damage_life;
    int has_bolt2_result;
    sl_bolt_result_t bolt2;
    double bolt2_fa_max, bolt2_fr, bolt2_torque;
    /* with a <structure> whose bolted ring is a level-1 beam (raceway_pass.h sl_flexible_bolts_t):
     * circle k's bolt checks (force, load cases, VDI 2230 R5, R8, R12) take the most loaded bolt's
     * working force from the flexible rings at the governing loads; the fatigue stays the rigid
     * ring's history */
    int bolt_flexible[2];
    double bolt_rigid_max[2];    /* N, the rigid ring's largest force at the same loads (the ratio) */
    /* the mounting face's lift-off at circle k's governing bolt load x its factor (ring.h sl_ring_lift_off,
     * a condensed ring's bolt block sl_ring_condensed_lift_off; known with the flexible bolts and VDI 2230 data) */
    int bolt_lift_known[2];
    double bolt_lift_arc[2];     /* rad of the circumference where a bolt's F_KR <= 0 (0: closed) */
    double bolt_lift_span[2];    /* rad, the longest lifted run */
    double bolt_lift_centre[2];  /* rad from the pressed side (the load frame): the most loaded bolt */
    double bolt_lift_open[2];    /* N, the opening force (FM,min - FZ) / (1 - Phi) */
    double bolt_lift_force[2];   /* N, x the factor: the most loaded bolt's working force, redistributed where the
                                    face opens (raceway_pass.h sl_flexible_bolts_lift_off) */
    double bolt_lift_force_linear[2]; /* N, x the factor: the same on the linear support */
    int bolt_lift_iterated[2];   /* 1: the face opened and was iterated in compression only */
    int bolt_lift_block[2];      /* 1: from a condensed ring's bolt block (linear: where the face opens, the
                                    bolts' redistribution is not verified; bolt_lift_force is the linear one) */
    size_t n_checks;
    sl_check_t *check;           /* work.check_cap of them, owned (sl_sizing_begin: never moved, so a
                                    check's address holds while others are added) */
    int pass;
    size_t n_notes;
    char note[SL_SIZING_MAX_NOTES][256];
    struct sl_raceway_pass *raceway; /* the load distribution (raceway_pass.h), owned; NULL without <raceway> */
    struct sl_roller_pass *roller;   /* a roller <raceway>'s distribution (roller_pass.h), owned; or NULL */
    size_t n_not_verified;       /* checks that could not be made for lack of data (sl_check_t.not_verified):
                                    pass says every check that was made passes; the choice takes such a
                                    candidate only when no fully verified one passes */
    sl_sizing_work_t work;       /* the analysis' own state of the candidate: no presenter reads it */
    int outside_rule;            /* a load outside the series' static rule: not verified (needs the maker's
                                    calculation), pass 0 whatever the other checks say */
} sl_sizing_t;

/* a sample kept for the film of a decimated trace */
typedef struct {
    double fa, fr, m, qd1, t, q;
    size_t k, phase;
} sl_film_pick_t;

/* A rainflow count of a load history (residue closed as a repeated history) with its
 * Palmgren-Miner damage on one or two S-N curves, in a form that merges exactly: the damage of
 * every closed cycle is summed without rounding (xsum.h), so consecutive pieces of a history
 * joined (sl_damage_count_join) give the very damage of the whole.  The curves' fatigue
 * records give the S-N line and the stress factor; their own sums are not used. */
typedef struct {
    sl_rainflow_t *rf;
    size_t n_curves;
    sl_fatigue_t fatigue[2];
    sl_xsum_t damage[2];
    size_t n;
    double buf[256];
    int status;                 /* SL_OK or the first failure */
} sl_damage_count_t;

/* Start counting the piece whose first load is sample first_index. */
int sl_damage_count_begin(sl_damage_count_t *d, const sl_fatigue_t *curves, size_t n_curves, uint64_t first_index);
void sl_damage_count_add(sl_damage_count_t *d, double load);
/* Count what is buffered (the end of a piece; the counter stays open). */
int sl_damage_count_pause(sl_damage_count_t *d);
/* d continues with b, the counter of the piece that follows (paused); b is freed. */
int sl_damage_count_join(sl_damage_count_t *d, sl_damage_count_t *b);
/* End the history: damage[i] per curve; frees the counter. */
int sl_damage_count_end(sl_damage_count_t *d, double *damage);
void sl_damage_count_abort(sl_damage_count_t *d);

/* One pass of a cycle for one candidate: the accumulators that every check of the bearing
 * needs, updated sample by sample (sl_sizing_stream_sample) in memory that does not grow
 * with the samples.  The caller streams the samples (run.c / analysis.c, or a history). */
typedef struct {
    const sl_dutycycle_t *dc;
    const sl_cycle_t *cy;
    size_t c;
    const sl_sizing_t *s;       /* read only: what sl_sizing_begin set (bearing, ratings, rule, ...) */
    sl_cycle_sizing_t *cs;      /* the accumulator the stream adds to (with the raceway's pass) */
    size_t k;                   /* samples seen */
    double prev_load, prev_q1, prev_qd1, prev_t;
    size_t phase;               /* the phase whose lubricant is cached */
    sl_lubricant_t lub;         /* the lubricant at that phase's temperature */
    double nu;                  /* its viscosity, mm^2/s */
    sl_rainflow_t *q1;          /* rainflow of the slewing angle, residue repeated */
    size_t q1_n;
    double q1_buf[256];
    double osc_small, osc_total, osc_largest, osc_full;
    sl_fatigue_t bolt_fatigue;
    sl_fatigue_t vdi_fatigue;   /* the same bolt stress on VDI 2230's S-N line (with <vdi2230>) */
    sl_damage_count_t bolts;    /* the bolt stress: damage on bolt_fatigue's and vdi_fatigue's lines */
    sl_fatigue_t bolt2_fatigue, vdi2_fatigue; /* the same for the second circle (bearing bolts2) */
    sl_damage_count_t bolts2;
    struct sl_flexible_fatigue *bolt_flex; /* the bolts' force on the flexible rings for the fatigue, or NULL */
    /* the piece of history this stream sees, samples k0.. (all of the cycle: k0 = 0), and its
     * sums kept exact (xsum.h) so that pieces join into the sums of the whole */
    size_t k0;
    sl_xsum_t sum_p, sum_theta, slewing_time, viscosity_rolling, service_damage, osc_sum_range;
    sl_ringload_sample_t first; /* the piece's first sample (q, qd point at first_q1, first_qd1) */
    double first_q1, first_qd1, first_load;
    double prev_ft, first_ft;   /* the tangential force per pinion of the sample before and of the piece's first */
    sl_xsum_t gear_time[SL_GEAR_LEVELS]; /* s in each level of the tooth force collective */
    double gear_up;             /* up-crossings of the normal force inside the piece */
    int film_head_open;         /* the piece began inside a film bucket still being filled */
    sl_film_pick_t film_head[6];/* that bucket's picks, once the piece has moved past it */
    int film_head_picks;
    double cos_a, sin_a, z;     /* of the contact angle, and the elements per load direction */
    /* a film trace of more than one sample per bucket: the film at each bucket's samples of the
     * smallest and largest speed |qd1| and ball load, its first and its last (film_pick),
     * evaluated when the bucket ends */
    sl_film_pick_t film_pick[6];
    int film_picks;
    int status;                 /* SL_OK or the first failure */
    const char *what;           /* what failed, for the message */
    char refusal[320];          /* the message of a sample the bearing's static rule refused */
    struct sl_raceway_stream *raceway; /* the load distribution's pass (raceway_pass.h), owned; or NULL */
    struct sl_roller_stream *roller;   /* a roller <raceway>'s pass (roller_pass.h), owned; or NULL */
} sl_sizing_stream_t;

/* Start bearing b over the duty of dc (which must have one): ratings, one cycle record per
 * cycle.  Fills s (release with sl_sizing_clear, also on failure). */
int sl_sizing_begin(const sl_dutycycle_t *dc, const sl_bearing_t *b, sl_sizing_t *s, sl_diag_t *diag);

/* Start the piece of cycle c (n_samples samples in all) that begins at sample k0, for s
 * (begun), into the cycle record cs (s->cycle[c] or the piece's own). */
int sl_sizing_stream_begin_piece(sl_sizing_stream_t *a, const sl_dutycycle_t *dc, size_t c, const sl_sizing_t *s,
                                 size_t n_samples, size_t k0, sl_cycle_sizing_t *cs, sl_diag_t *diag);

/* The piece has ended (its last sample given): count what is buffered; the stream stays open
 * for sl_sizing_stream_join. */
int sl_sizing_stream_pause(sl_sizing_stream_t *a, sl_diag_t *diag);

/* a, over samples [0, k) of the cycle, continues with b, the paused piece that begins at
 * sample k: a then holds the figures of [0, end of b), bit for bit as one stream over them;
 * b's counters are freed (its cycle record's film trace is left to its owner). */
int sl_sizing_stream_join(sl_sizing_stream_t *a, sl_sizing_stream_t *b, sl_diag_t *diag);

/* sl_sizing_begin for a variant of a design study, which draws nothing: its traces keep
 * SL_STUDY_TRACE_BUCKETS, and the raceway's limiting load diagram and its life from the element loads
 * (information, in no check) are not computed; every check is the same.
 * With defer_raceway a bearing with <raceway> begins without its load distribution
 * (raceway_deferred): its result is undecided (pass 0; may_pass: 1 when every check the
 * distribution leaves in the verdict passes), for run.h to begin it again in full when the
 * choice can fall on it. */
int sl_sizing_begin_study(const sl_dutycycle_t *dc, const sl_bearing_t *b, int defer_raceway, sl_sizing_t *s,
                          sl_diag_t *diag);

/* 1 when the load distribution (raceway_pass.h) takes check c out of the verdict: the closed-form
 * static checks, which it keeps as cross-checks. */
int sl_sizing_check_replaced_by_raceway(const sl_check_t *c);

/* The static safety the verdict takes: with <raceway> the load distribution's (p_lim/p_max)^3
 * (the raceway_pressure check's value), else the closed form's minimum (s->static_safety); NAN
 * for a study's candidate whose distribution was left out. */
double sl_sizing_verdict_static_safety(const sl_sizing_t *s);

/* 1 when candidate a comes before b in the choice's order: the smaller pitch diameter, then the
 * smaller C0a, then the first (index_a < index_b). */
int sl_sizing_precedes(const sl_sizing_t *a, size_t index_a, const sl_sizing_t *b, size_t index_b);

/* Start cycle c of n_samples samples for s (begun). */
int sl_sizing_stream_begin(sl_sizing_stream_t *a, const sl_dutycycle_t *dc, size_t c, const sl_sizing_t *s,
                           size_t n_samples, sl_diag_t *diag);

/* The next sample of the cycle. */
void sl_sizing_stream_sample(sl_sizing_stream_t *a, const sl_ringload_sample_t *x);

/* 1 when the stream of a piece that begins after the cycle's first sample needs the samples
 * before it replayed (sl_sizing_stream_replay): the raceway pass's warm-started solves. */
int sl_sizing_stream_replays(const sl_sizing_stream_t *a);

/* A sample before the piece's first, replayed: the raceway's solves only (raceway_pass.h
 * sl_raceway_stream_replay), nothing counted. */
void sl_sizing_stream_replay(sl_sizing_stream_t *a, const sl_ringload_sample_t *x);

/* End the cycle: the per-cycle figures of s->cycle[c].  Errors name the bearing and cycle. */
int sl_sizing_stream_end(sl_sizing_stream_t *a, sl_diag_t *diag);

/* Free what a stream holds (after a failure elsewhere).  A zeroed stream is a no-op. */
void sl_sizing_stream_abort(sl_sizing_stream_t *a);

/* Every check of the bearing from its cycles (all streamed). */
int sl_sizing_finish(const sl_dutycycle_t *dc, sl_sizing_t *s, sl_diag_t *diag);

/* Run every check of bearing b over the duty of dc, streaming the histories history[c]
 * (for tests and library users that hold them).  Fills s (release with sl_sizing_clear). */
int sl_sizing_evaluate(const sl_dutycycle_t *dc, const sl_ringload_history_t *const *history,
                       const sl_bearing_t *b, sl_sizing_t *s, sl_diag_t *diag);

/* Sample k of a history as the kernel hands it to a sink; q, qd, qdd, joint_force are the
 * caller's arrays of h->n_joints. */
void sl_sizing_history_sample(const sl_ringload_history_t *h, size_t k, double *q, double *qd,
                              double *qdd, double *joint_force, sl_ringload_sample_t *x);

/* The structural details of the ring (independent of the bearing): damage over the target
 * life of the duty, one check per detail. */
typedef struct {
    size_t n_checks;
    sl_check_t check[SL_DUTYCYCLE_MAX_DETAILS];
    double damage_per_hour[SL_DUTYCYCLE_MAX_DETAILS];
    int pass;               /* no check that was made fails */
    size_t n_not_verified;  /* checks that could not be made: a duty of spectra only (no load sequence, so no
                               load cycle of the detail); never a pass (sl_check_t.not_verified) */
} sl_structure_t;

int sl_sizing_structure(const sl_dutycycle_t *dc, const sl_ringload_history_t *const *history,
                        sl_structure_t *s, sl_diag_t *diag);

/* The structure's checks from the damage of one cycle of each detail, damage[d * n_cycles + c]
 * (cycles outside the duty: ignored). */
void sl_sizing_structure_from(const sl_dutycycle_t *dc, const double *damage, sl_structure_t *s);

/* Weight of cycle c in the duty: cycles per operating hour of the machine. */
double sl_sizing_cycles_per_hour(const sl_dutycycle_t *dc, size_t c);

/* The checks a candidate of dc can have: SL_SIZING_FIXED_CHECKS and three per load case. */
size_t sl_sizing_check_cap(const sl_dutycycle_t *dc);

/* The next free check of s, cleared; NULL when its work.check_cap are taken (then s fails:
 * work.checks_full, pass 0, and sl_sizing_finish returns SL_EINTERNAL naming it). */
sl_check_t *sl_sizing_new_check(sl_sizing_t *s);

/* A note of the candidate (s->note; text cut at 255 characters); beyond SL_SIZING_MAX_NOTES s
 * fails as with the checks: work.notes_full, pass 0, and sl_sizing_finish returns SL_EINTERNAL naming it. */
void sl_sizing_note(sl_sizing_t *s, const char *text);

/* A new check filled in (id, name, value, limit, unit, utilisation, basis; pass when the
 * utilisation is at most 1), or NULL when the array is full; the candidate's verdict is left
 * to the caller (sizing.c's own checks take it, the load distribution's passes take it again). */
sl_check_t *sl_sizing_push_check(sl_sizing_t *s, const char *id, const char *name, double value, double limit,
                                 const char *unit, double utilisation, const char *basis);

/* A check of kind id that cannot be made for lack of data: "not verified" (sl_check_t.not_verified),
 * never a pass; needs names the data the maker must supply.  It leaves s->pass as it is and
 * counts in s->n_not_verified. */
void sl_sizing_add_not_verified(sl_sizing_t *s, const char *id, const char *name, const char *needs);

/* The chosen candidate: the one with the smallest pitch diameter that passes every check
 * (ties: the smaller C0a), among the candidates whose every check could be made; only when none
 * of those passes, among the candidates that pass every check that could be made (their
 * n_not_verified says what is open); -1 when none passes. */
int sl_sizing_choose(const sl_sizing_t *results, size_t n);

/* The candidate every page, table and file shows in detail: the chosen one; when none passes,
 * the closest to passing (the smallest of the largest utilisations of its checks; ties: the
 * first).  -1 when there are no candidates.  The one rule for it: presenters never choose. */
int sl_sizing_shown(const sl_sizing_t *results, size_t n);

void sl_sizing_clear(sl_sizing_t *s);

#endif
