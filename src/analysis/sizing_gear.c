/* SPDX-License-Identifier: Apache-2.0 */
/* sizing_gear.c — the ring gear checks: the peak tangential force and the force collective
 * against the maker's normal force. */
#include "sizing_internal.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "base.h"
#include "fatigue.h"
#include "loadcase.h"
#include "lubrication.h"
#include "rainflow.h"
#include "raceway_pass.h"
#include "roller_pass.h"

/* the slew drive's torque collective over the target life: the cycles' time per level times
 * their rate, and the spectra's rows at the friction torque MR of their load while the ring
 * turns (no Q1 is known for a row: at rest or without friction= the row's torque is 0) */
static void gear_collective(const sl_dutycycle_t *dc, sl_sizing_t *s)
{
    const sl_bearing_t *b = s->bearing;
    double life = dc->duty.target_hours;
    s->has_gear_collective = 1;
    s->gear_force_working = s->gear_force_max;
    for (size_t c = 0; c < s->n_cycles; c++) {
        const sl_cycle_sizing_t *cs = &s->cycle[c];
        if (!cs->in_duty)
            continue;
        double rate = sl_sizing_cycles_per_hour(dc, c);
        for (size_t l = 0; l < SL_GEAR_LEVELS; l++)
            s->gear_hours[l] += cs->gear_time[l] / 3600.0 * rate * life;
        s->gear_cycles_above_normal += cs->gear_excursions * rate * life;
    }
    for (size_t u = 0; u < dc->duty.n_uses; u++) {
        const sl_use_t *use = &dc->duty.use[u];
        if (use->cycle != (size_t)-1 || use->spectrum >= dc->n_spectra)
            continue;
        const sl_spectrum_t *sp = &dc->spectrum[use->spectrum];
        for (size_t r = 0; r < sp->n_rows; r++) {
            const sl_spectrum_row_t *row = &sp->row[r];
            double t = row->revolutions_per_hour > 0.0 && b->friction > 0.0
                           ? sl_bearing_friction_torque(b, row->fa, row->fr, row->m, b->friction) : 0.0;
            double ft = sl_bearing_tangential_force(t, b->gear_diameter, b->gear_pinions);
            s->gear_hours[sl_bearing_gear_level(s->gear_edge_force, ft)] += use->share * row->time_share * life;
            if (ft > s->gear_force_working)
                s->gear_force_working = ft;
            if (ft > b->gear_ft_normal && row->time_share > 0.0)
                s->gear_cycles_above_normal += 1.0; /* a row held above normal: one load cycle, its hours below */
        }
    }
    for (size_t l = 0; l < SL_GEAR_LEVELS; l++) {
        s->gear_hours_total += s->gear_hours[l];
        if (l >= SL_GEAR_LEVEL_NORMAL)
            s->gear_hours_above_normal += s->gear_hours[l];
    }
}

/* the tooth force collective against the maker's normal force.  Rothe Erde / Liebherr
 * catalogues [U: the makers' gear pages were not readable here]: the normal tangential force
 * is carried for the whole life, the maximum is the occasional peak.  With the maker's
 * permitted load cycles above normal (gear@cycles-above-normal) the count over the life is
 * checked against them; without, none is permitted: the working peak against the normal. */
static sl_check_t *gear_normal_check(sl_sizing_t *s)
{
    const sl_bearing_t *b = s->bearing;
    char basis[256];
    double fn = b->gear_ft_normal, n = s->gear_cycles_above_normal;
    if (b->has_gear_cycles) {
        double np = b->gear_cycles_above_normal;
        snprintf(basis, sizeof basis, "load cycles above the normal %.1f kN per pinion (up-crossings) over the target "
                 "life, %.4g h of it, against the maker's permitted %.4g (the peak against the maximum)", fn * 1e-3,
                 s->gear_hours_above_normal, np);
        return sizing_add_check(s, SL_CHECK_GEAR_NORMAL, "gear load cycles above normal", n, np, "",
                                np > 0.0 ? n / np : (n > 0.0 ? INFINITY : 0.0), basis);
    }
    snprintf(basis, sizeof basis, "normal force: carried for the whole life; no permitted count above it given "
             "(gear@cycles-above-normal), so none: %.4g load cycles, %.4g h above normal over the target life",
             n, s->gear_hours_above_normal);
    return sizing_add_check(s, SL_CHECK_GEAR_NORMAL, "gear tangential force (normal)", s->gear_force_working, fn, "N",
                            s->gear_force_working / fn, basis);
}

/* the gear checks of a bearing with <gear> when the slew torque Q1 is not known (a cycle measured
 * without it, or no working cycle in the duty): not verified (sizing.h), each in its own unit */
static void gear_not_verified(sl_sizing_t *s, const char *needs)
{
    size_t k = s->n_checks;
    sl_sizing_add_not_verified(s, SL_CHECK_GEAR_FORCE, "gear tangential force (peak)", needs);
    if (s->n_checks > k)
        snprintf(s->check[k].unit, sizeof s->check[k].unit, "N");
    k = s->n_checks;
    sl_sizing_add_not_verified(s, SL_CHECK_GEAR_NORMAL, s->bearing->has_gear_cycles ? "gear load cycles above normal"
                                                                                   : "gear tangential force (normal)",
                               needs);
    if (s->n_checks > k && !s->bearing->has_gear_cycles)
        snprintf(s->check[k].unit, sizeof s->check[k].unit, "N");
}

/* the ring gear: the peak drive torque's tangential force per pinion against the maker's
 * maximum permissible force (bearing.h sl_bearing_gear_check) */
void sizing_gear_check(const sl_dutycycle_t *dc, sl_sizing_t *s)
{
    const sl_bearing_t *b = s->bearing;
    size_t wc = 0;
    s->torque_max = 0.0;
    for (size_t c = 0; c < s->n_cycles; c++)
        if (s->cycle[c].in_duty && s->cycle[c].torque_max > s->torque_max) {
            s->torque_max = s->cycle[c].torque_max;
            wc = c;
        }
    for (size_t c = 0; c < s->n_cycles; c++)
        if (s->cycle[c].in_duty && s->cycle[c].torque_unknown) {
            if (b->has_gear || b->friction > 0.0)
                sl_sizing_notef(s, "turning torque and gear check not computed: cycle '%s' is measured without the slew "
                            "torque Q1", dc->cycle[c].name);
            char needs[200];
            snprintf(needs, sizeof needs, "the slew torque Q1 of every working cycle (cycle '%.120s' is measured "
                     "without it)", dc->cycle[c].name);
            if (b->has_gear) /* the gear's data is given, the torque is not known: not verified, never a pass */
                gear_not_verified(s, needs);
            return;
        }
    size_t in_duty = 0;
    for (size_t c = 0; c < s->n_cycles; c++)
        in_duty += s->cycle[c].in_duty;
    if (b->has_gear && in_duty == 0) { /* spectra only: a row holds no Q1, the drive's peak is not known */
        gear_not_verified(s, "the slew torque Q1 of a working cycle in the duty (a spectrum row holds none)");
        return;
    }
    s->has_turning_torque = b->friction > 0.0; /* every sample has Q1: the friction torque is added */
    if (b->friction > 0.0 && !b->has_gear && s->torque_max > 0.0)
        sl_sizing_notef(s, "%s", "turning torque computed (Q1 and the friction torque); no <gear> data: no gear check");
    if (!b->has_gear)
        return;
    if (!(b->friction > 0.0))
        sl_sizing_notef(s, "%s", "gear check without the bearing's friction torque (no friction= given): the slew torque Q1 alone");
    sl_bearing_gear_check_t g;
    sl_diag_t d;
    if (sl_bearing_gear_check(s->torque_max, b->gear_diameter, b->gear_pinions, b->gear_ft_normal, b->gear_ft_maximum,
                              &g, &d) != SL_OK)
        return;
    s->gear_force_max = g.ft;
    char basis[256];
    snprintf(basis, sizeof basis, "Ft = 2 T / (d0 n) with T = |Q1 +- MR| the slewing drive's peak torque (MR: Rothe "
             "Erde's friction torque, mu %.3g), against the maker's maximum %.1f kN per pinion (normal %.1f kN)",
             b->friction, b->gear_ft_maximum * 1e-3, b->gear_ft_normal * 1e-3);
    sl_check_t *c = sizing_add_check(s, SL_CHECK_GEAR_FORCE, "gear tangential force (peak)", g.ft, b->gear_ft_maximum, "N",
                                     g.maximum_ratio, basis);
    if (c && s->torque_max > 0.0) {
        const sl_cycle_sizing_t *cs = &s->cycle[wc];
        sizing_where(c, dc, wc, cs->torque_phase, cs->torque_sample, cs->torque_time);
    }
    gear_collective(dc, s);
    c = gear_normal_check(s);
    if (c && s->torque_max > 0.0 && s->gear_force_working == s->gear_force_max) {
        const sl_cycle_sizing_t *cs = &s->cycle[wc];
        sizing_where(c, dc, wc, cs->torque_phase, cs->torque_sample, cs->torque_time);
    }
}
