/* SPDX-License-Identifier: Apache-2.0 */
/* checks.h — the one home of the check identifiers: every kind of check the analysis makes
 * (sizing.h, raceway_pass.h, hydraulics.h) and that the outputs name or match. */
#ifndef SL_CHECKS_H
#define SL_CHECKS_H

/* The stable identifiers of the kinds of check (sl_check_t.id, the JSON's "id"): one per
 * kind, never renamed (a new kind gets a new identifier).  name is the human label. */
#define SL_CHECK_STATIC_SAFETY "static_safety"             /* value: safety factor, limit: the application factor */
#define SL_CHECK_RATING_LIFE "rating_life"                 /* Lnm against the target life */
#define SL_CHECK_BOLT_FORCE "bolt_force"                   /* most loaded bolt against its permissible force */
#define SL_CHECK_BOLT_FATIGUE_DAMAGE "bolt_fatigue_damage" /* Miner damage of the bolts over the target life */
#define SL_CHECK_BOLT_STATIC_SAFETY "bolt_static_safety"   /* along the load ray to the maker's bolt curve */
#define SL_CHECK_DETAIL_DAMAGE "detail_damage"             /* Miner damage of a structural detail (one per detail) */
#define SL_CHECK_SERVICE_LIFE "service_life"               /* life by the maker's service-life curve against the target */
#define SL_CHECK_LOADCASE_STATIC "loadcase_static_safety"  /* one per load case: safety against the case's fstat */
#define SL_CHECK_LOADCASE_BOLT_FORCE "loadcase_bolt_force" /* one per load case: most loaded bolt against its permissible force */
#define SL_CHECK_BOLT_WORKING_STRESS "bolt_working_stress" /* VDI 2230 R8: sigma_red / Rp0.2 at the largest bolt load */
#define SL_CHECK_BOLT_CLAMP_LOAD "bolt_clamp_load"         /* VDI 2230 R5: the required residual clamp load / F_KR */
#define SL_CHECK_BOLT_ENDURANCE "bolt_endurance"           /* VDI 2230 R9: Miner damage of the bolt load's spectrum */
#define SL_CHECK_BOLT_SURFACE_PRESSURE "bolt_surface_pressure" /* VDI 2230 R10: p under head and nut against pG */
#define SL_CHECK_BOLT_THREAD_ENGAGEMENT "bolt_thread_engagement" /* VDI 2230 R11: the minimum engagement / the nut's */
#define SL_CHECK_BOLT_SLIP "bolt_slip"                     /* VDI 2230 R12: S_G F_KQerf (Fr, turning torque) / F_KR */
#define SL_CHECK_GEAR_FORCE "gear_tangential_force"       /* the peak tangential force per pinion against the maximum */
#define SL_CHECK_GEAR_NORMAL "gear_normal_force"          /* the tooth force collective against the normal force */
#define SL_CHECK_SERIES_RULE "series_rule"                 /* the largest Fr / |Fa| against the series' Fr limit (KD 320,
                                                              RD 700): above it not verified, the maker's calculation */
#define SL_CHECK_SMALL_OSCILLATION "small_oscillation"     /* oscillations of q1 below the critical angle per hour: none
                                                              permitted without the periodic full rotations (false
                                                              brinelling, fretting) */

/* the raceway's load distribution (raceway_pass.h) */
#define SL_CHECK_RACEWAY_PRESSURE "raceway_pressure"     /* (p_lim/p_max)^3 against the required safety */
#define SL_CHECK_RACEWAY_TRUNCATION "raceway_truncation" /* reach of the ellipse over the edge angle, rad */
#define SL_CHECK_RACEWAY_CASE_DEPTH "raceway_case_depth" /* required hardening depth against the given, m */
#define SL_CHECK_STRUCTURE_DEFLECTION "structure_deflection" /* a ring's seat deflection against the maker's, m
                                                             (the flexible rings, sl_raceway_pass_flexible) */

/* the hydraulic cylinders (hydraulics.h) */
#define SL_CHECK_CYLINDER_PRESSURE "cylinder_pressure" /* peak pressure of a cylinder against its relief pressure */

/* every bolt check's identifier begins so (SL_CHECK_BOLT_*): the report groups them */
#define SL_CHECK_BOLT_PREFIX "bolt_"

#endif
