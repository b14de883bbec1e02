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
#include "status.h"
#include "trace.h"

/* The checks of one candidate: at most SL_SIZING_FIXED_CHECKS of the duty (every kind once, the
 * bolt kinds once per bolt circle) and three per load case (static safety, and the bolt force of
 * each circle): sl_sizing_begin sizes the candidate's array so (sl_sizing_check_cap), at most
 * SL_SIZING_MAX_CHECKS.  Should it ever be full, the sizing fails (sl_sizing_finish), never a silent drop. */
#define SL_SIZING_FIXED_CHECKS 48
#define SL_SIZING_MAX_CHECKS (SL_SIZING_FIXED_CHECKS + 3 * SL_DUTYCYCLE_MAX_LOADCASES)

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
    char basis[384];        /* the formula or rule (a curve name of 63 and a signal of 15 characters fit, and
                               a fatigue check's note on the spectra not in it: sizing_spectra_note) */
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

/* One candidate's sizing: the product, what the presenters read and print (the checks, notes,
 * figures and limits; the raceway's and roller's in raceway_result.h, roller_result.h).  The
 * analysis fills it in three steps (sizing_acc.h): sl_sizing_begin (the bearing, its ratings, rule,
 * critical angle, gear levels, the cycle records zeroed), which the streams read and do not
 * write (sl_sizing_stream_t.s is const); the streams, which add only to the cycle records
 * cycle[c] and the raceway's pass; sl_sizing_finish (the duty's figures, the checks, the notes,
 * pass), after which the outputs read it, const.  Its running state is the accumulator acc, which
 * it owns and no presenter can read (an incomplete type outside the analysis). */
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
    sl_check_t *check;           /* acc->check_cap of them, owned (sl_sizing_begin: never moved, so a
                                    check's address holds while others are added) */
    int pass;
    size_t n_notes;
    char **note;                 /* n_notes of them, each owned and whole: a list that grows (sl_sizing_note) */
    struct sl_raceway_pass *raceway; /* the load distribution (raceway_pass.h), owned; NULL without <raceway> */
    struct sl_roller_pass *roller;   /* a roller <raceway>'s distribution (roller_pass.h), owned; or NULL */
    size_t n_not_verified;       /* checks that could not be made for lack of data (sl_check_t.not_verified):
                                    pass says every check that was made passes; the choice takes such a
                                    candidate only when no fully verified one passes */
    struct sl_sizing_acc *acc;   /* the analysis' own state of the candidate (sizing_acc.h), owned: an incomplete
                                    type here, so a presenter cannot read it */
    int outside_rule;            /* a load outside the series' static rule: not verified (needs the maker's
                                    calculation), pass 0 whatever the other checks say */
    int raceway_undecided;       /* a study's variant whose <raceway> was left out (sizing_acc.h: begun with
                                    defer_raceway): the load distribution's checks not made, pass 0 (undecided)
                                    and no static safety the verdict takes (sl_sizing_verdict_static_safety NAN);
                                    set by sl_sizing_finish */
    int may_pass;                /* raceway_undecided: every check the distribution leaves in the verdict passes */
} sl_sizing_t;

/* 1 when the load distribution (raceway_pass.h) takes check c out of the verdict: the closed-form
 * static checks, which it keeps as cross-checks. */
int sl_sizing_check_replaced_by_raceway(const sl_check_t *c);

/* The static safety the verdict takes: with <raceway> the load distribution's (p_lim/p_max)^3
 * (the raceway_pressure check's value), else the closed form's minimum (s->static_safety); NAN
 * for a study's candidate whose distribution was left out (s->raceway_undecided). */
double sl_sizing_verdict_static_safety(const sl_sizing_t *s);

/* 1 when candidate a comes before b in the choice's order: the smaller pitch diameter, then the
 * smaller C0a, then the first (index_a < index_b). */
int sl_sizing_precedes(const sl_sizing_t *a, size_t index_a, const sl_sizing_t *b, size_t index_b);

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
