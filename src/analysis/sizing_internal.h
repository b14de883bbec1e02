/* SPDX-License-Identifier: Apache-2.0 */
/* sizing_internal.h — the helpers the files of the sizing share (sizing.c, sizing_stream.c,
 * sizing_life.c, sizing_gear.c, sizing_bolts.c); not installed, not an interface. */
#ifndef SL_SIZING_INTERNAL_H
#define SL_SIZING_INTERNAL_H

#include "sizing.h"
#include "sizing_acc.h"
#include "lubrication.h"
#include "raceway_pass.h"

/* the basis of a bolt force from the flexible rings (raceway_pass.h sl_flexible_bolts_t) */
#define FLEXIBLE_BOLT_BASIS "most loaded bolt on the flexible ring and its structure (ring.h sl_ring_bolt_forces)"
/* the bolts' fatigue from the flexible rings (raceway_pass.h sl_flexible_fatigue_t) */
#define FLEXIBLE_FATIGUE_BASIS "; flexible rings on this structure (the most loaded bolt at load levels solved on them)"

/* one bolt circle's checks: the first <bolts> (k 0: the ids and names as they always were) or the
 * other ring's (k 1: ids with the suffix "_inner" / "_outer", names led by the ring) */
typedef struct {
    int k;
    sl_bearing_bolts_t c;
    char suffix[12];
    char label[24];
} circle_t;

/* a check pushed (sl_sizing_push_check); a failing one fails the candidate */
sl_check_t *sizing_add_check(sl_sizing_t *s, const char *id, const char *name, double value, double limit,
                             const char *unit, double utilisation, const char *basis);
/* bolt circle k of bearing b (circle_t) */
void sizing_circle_init(const sl_bearing_t *b, int k, circle_t *cc);
/* a check of bolt circle cc: its id with the circle's suffix, its name led by the ring */
sl_check_t *sizing_circle_check(sl_sizing_t *s, const circle_t *cc, const char *id, const char *name, double value,
                                double limit, const char *unit, double utilisation, const char *basis);
/* the governing sample k of cycle c (in phase ph at time t): as text and as fields */
void sizing_where(sl_check_t *chk, const sl_dutycycle_t *dc, size_t c, size_t ph, size_t k, double t);
/* the governing load combination of a check: its signed ring load and the factor applied */
void sizing_loads(sl_check_t *chk, double fa, double fr, double m, double factor);

/* A fatigue check's note on a duty of working cycles and spectra: the spectra's share of the
 * operating time is not in the damage (a row is a steady level of the ring load, so it gives no
 * load cycle of `what`), as "; not in it: ..." into dst; "" when the duty has no spectrum in use
 * or no working cycle (spectra only: the check is not verified, sizing.h). */
void sizing_spectra_note(const sl_dutycycle_t *dc, const char *what, char *dst, size_t size);
/* the film of the most loaded element: elliptical (ball) or line (roller) contact; a bearing
 * with a <raceway> has its own conformity, of the inner ring (the film's contact): the
 * lubricant's is the fallback of older files (the loader refuses the two differing) */
sl_film_t sizing_element_film(const sl_lubricant_t *l, const sl_bearing_t *b, double q, double u);
/* mean entrainment speed of a ring turning at w rad/s: (Dpw/4)(1 - gamma^2) |w| */
double sizing_entrainment_speed(const sl_bearing_t *b, double w);
/* 1 when the bearing's static check is read on its series' rule with an Fr limit (KD 320, RD 700) */
int sizing_rule_has_fr_limit(const sl_sizing_t *s);
/* the message of an inner failure, copied out of diag before diag is rewritten with it */
const char *sizing_inner_message(const sl_diag_t *diag, char *buf, size_t size);
/* one side of a rigid ring unloaded by the moment: M above Fa Dpw / 4, where the element load
 * Fa / Z + 4 M cos(psi) / (Z Dpw) (DG03 App. B at alpha = 90 deg) reaches 0 on the far side and
 * the load passes to the other contact pair (or row) */
int sizing_side_unloaded(const sl_bearing_t *b, double fa, double m);
/* the life checks (sizing_life.c): Pe and L10 over cycles and spectra, a_ISO, DG03, the service life */
int sizing_life_checks(const sl_dutycycle_t *dc, sl_sizing_t *s, sl_diag_t *diag);
/* the ring gear: the peak drive torque's tangential force per pinion against the maker's
 * maximum permissible force (bearing.h sl_bearing_gear_check) */
void sizing_gear_check(const sl_dutycycle_t *dc, sl_sizing_t *s);
/* the most loaded bolt of circle k at a working ring load: the flexible rings' (fb on for it) or the
 * rigid ring's 4 M / (n Db) - Fa / n */
int sizing_circle_bolt_force(sl_sizing_t *s, sl_flexible_bolts_t *fb, int k, double fa, double fr, double m,
                             double factor, double *f, sl_diag_t *diag);
/* the working cycles' lift-off (Fa < 0), said with its first instant; and, once, where the
 * moment passes one side's load to the other contact pair (normal under a tilting moment, said
 * for the raceway's and the bolts' sake) */
void sizing_lift_off_note(const sl_dutycycle_t *dc, sl_sizing_t *s, size_t reversed_cases);
/* a bolt check that cannot be made, with the unit its figures would have (the schema's per id) */
void sizing_bolt_not_verified(sl_sizing_t *s, const circle_t *cc, const char *id, const char *name,
                              const char *needs, const char *unit);
/* the checks of bolt circle k (circle_t): the most loaded bolt against its permissible force, and
 * VDI 2230 (or the EN 1993-1-9 damage and VDI 2230 not verified without its data) */
int sizing_circle_checks(const sl_dutycycle_t *dc, sl_sizing_t *s, int k, const sl_spectrum_t *bolt_sp, size_t bolt_row,
                         sl_diag_t *diag);
/* the flexible bolts: each cycle's bolt-governing sample solved on the flexible rings, the
 * largest into s->bolt_force_max (bolt2_force_max) in place of the rigid ring's */
int sizing_cycles_flexible_bolts(const sl_dutycycle_t *dc, sl_sizing_t *s, sl_flexible_bolts_t *fb, sl_diag_t *diag);
/* the note of the flexible bolts: the largest force against the rigid ring's, and the face's lift-off */
int sizing_flexible_bolts_note(sl_sizing_t *s, const sl_flexible_bolts_t *fb, sl_diag_t *diag);

#endif /* SL_SIZING_INTERNAL_H */
