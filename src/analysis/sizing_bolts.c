/* SPDX-License-Identifier: Apache-2.0 */
/* sizing_bolts.c — the fixing bolts' checks: the most loaded bolt (rigid or flexible rings),
 * VDI 2230 R5..R12, the EN 1993-1-9 damage, the lift-off notes. */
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

/* the most loaded bolt of circle k at a working ring load: the flexible rings' (fb on for it) or the
 * rigid ring's 4 M / (n Db) - Fa / n */
int sizing_circle_bolt_force(sl_sizing_t *s, sl_flexible_bolts_t *fb, int k, double fa, double fr, double m,
                                    double factor, double *f, sl_diag_t *diag)
{
    sl_bearing_bolts_t c;
    sl_bearing_bolts_of(s->bearing, k, &c);
    *f = k ? sl_bearing_circle_bolt_force(&c, fa, m) : sl_bearing_bolt_force(s->bearing, fa, m);
    if (!fb || !fb->on[k])
        return SL_OK;
    if (fb->rows) /* a spectrum's row: the rigid ring's largest at the same loads, for the ratio */
        s->bolt_rigid_max[k] = fmax(s->bolt_rigid_max[k], *f);
    return sl_flexible_bolts_force(fb, s, k, fa, fr, m, factor, f, diag);
}

/* the working cycles' lift-off (Fa < 0), said with its first instant; and, once, where the
 * moment passes one side's load to the other contact pair (normal under a tilting moment, said
 * for the raceway's and the bolts' sake) */
void sizing_lift_off_note(const sl_dutycycle_t *dc, sl_sizing_t *s, size_t reversed_cases)
{
    size_t reversed = 0, samples = 0;
    for (size_t c = 0; c < s->n_cycles; c++) {
        const sl_cycle_sizing_t *cs = &s->cycle[c];
        if (!cs->in_duty)
            continue;
        reversed += cs->reversed_samples;
        samples += cs->samples;
        if (cs->lift_off_samples == 0)
            continue;
        sl_sizing_notef(s, "cycle '%.63s': Fa < 0 in %zu samples (the upper carriage lifts off the ring), "
                 "the first at %.63s, t = %.2f s", dc->cycle[c].name, cs->lift_off_samples,
                 dc->cycle[c].phase[cs->lift_off_phase].name, cs->lift_off_time);
    }
    if (reversed || reversed_cases) {
        sl_sizing_notef(s, "M > Fa Dpw / 4 in %zu of %zu samples and %zu of %zu load cases: on one side the "
                 "load passes to the other contact pair (a tilting-moment bearing; a rigid ring)", reversed, samples,
                 reversed_cases, dc->n_loadcases);
    }
}

/* a bolt check that cannot be made, with the unit its figures would have (the schema's per id) */
void sizing_bolt_not_verified(sl_sizing_t *s, const circle_t *cc, const char *id, const char *name,
                                     const char *needs, const char *unit)
{
    size_t n = s->n_checks;
    char cid[32], cname[112];
    snprintf(cid, sizeof cid, "%.23s%.7s", id, cc->suffix);
    snprintf(cname, sizeof cname, "%.12s%.99s", cc->label, name);
    sl_sizing_add_not_verified(s, cid, cname, needs);
    if (s->n_checks > n)
        snprintf(s->check[n].unit, sizeof s->check[n].unit, "%s", unit);
}

/* VDI 2230 R10 and R11 (bolt.h) of the joint's result r, or "not verified" where data are missing */
static void vdi_pressure_engagement(sl_sizing_t *s, const circle_t *cc, const sl_bolt_result_t *r)
{
    const sl_bolt_joint_t *j = &cc->c.vdi;
    char basis[256];
    double pg = j->tapped ? j->pressure_limit_head : fmin(j->pressure_limit_head, j->pressure_limit_nut);
    if (r->pressure_ratio > 0.0) {
        snprintf(basis, sizeof basis, "VDI 2230 R10 [S]: p = (FM,zul + Phi FA,max) / Ap,min, Ap,min = %.1f mm2 (%s), "
                 "against pG %.0f MPa under head %.0f%s", r->ap_min * 1e6, j->washer_diameter > 0.0 ? "washers" : "dW, dh",
                 pg * 1e-6, j->pressure_limit_head * 1e-6, j->tapped ? " (tapped: no nut)" : " and nut");
        if (!j->tapped) {
            size_t n = strlen(basis);
            snprintf(basis + n, sizeof basis - n, " %.0f MPa", j->pressure_limit_nut * 1e-6);
        }
        sizing_circle_check(s, cc, SL_CHECK_BOLT_SURFACE_PRESSURE, "bolt surface pressure (head and nut, VDI 2230)", r->p_max, pg,
                         "Pa", r->pressure_ratio, basis);
    } else
        sizing_bolt_not_verified(s, cc, SL_CHECK_BOLT_SURFACE_PRESSURE, "bolt surface pressure (head and nut, VDI 2230)",
                                 "the limiting surface pressure pG of the parts (<vdi2230> pressure-limit-head)", "Pa");
    if (isfinite(r->engagement_ratio)) {
        snprintf(basis, sizeof basis, "VDI 2230 R11 [S]: the bolt breaks before a thread strips: m_eff,min %.2f mm "
                 "against %s %.2f mm", r->m_min * 1e3, j->tapped ? "the tapped engagement" : "the nut's height",
                 r->m_have * 1e3);
        sizing_circle_check(s, cc, SL_CHECK_BOLT_THREAD_ENGAGEMENT, "bolt thread engagement (VDI 2230)", r->m_min, r->m_have, "m",
                         r->engagement_ratio, basis);
    } else
        sizing_bolt_not_verified(s, cc, SL_CHECK_BOLT_THREAD_ENGAGEMENT, "bolt thread engagement (VDI 2230)", j->tapped
                                 ? "the tapped hole's engagement length and the ring's tensile strength (<vdi2230> "
                                   "engagement, internal-strength)"
                                 : "the nut's width across flats and height (<vdi2230> nut-width, nut-height)", "m");
}

/* the working cycles in the duty: none when it is of spectra only */
static size_t duty_cycles(const sl_sizing_t *s)
{
    size_t n = 0;
    for (size_t c = 0; c < s->n_cycles; c++)
        n += s->cycle[c].in_duty ? 1 : 0;
    return n;
}

/* what a bolt's fatigue check needs on a duty of spectra only: a spectrum row is a held load and
 * its share of time, with no sequence, so no rainflow cycle of the bolt load is known */
static const char spectra_only_fatigue[] = "a working cycle in the duty (a spectrum's rows give no load sequence, so no load cycle)";

/* VDI 2230 R12: the transverse force per bolt from the largest Fr and the largest turning torque
 * (the slew drive's |Q1| and the raceway friction torque: all of it passes the joint of the gear's
 * ring, a bound for the other; with both rings bolted each circle carries all of it, T from the
 * drive through one joint, the bearing, the other joint), as F_Q = (Fr + 2 T / Db) / n with the
 * circle's own n and Db.  The loads are the working loads, without the application factor or a
 * load case's fstat: VDI 2230-1:2015 R12 puts the whole required safety in S_G (1.25 static, 1.8
 * alternating) on F_Qmax and F_KR,min = F_M,zul / alpha_A - (1 - Phi_en) F_A,max - F_Z at the
 * working F_A,max; fs on the loads as well would factor the safety twice (issue 23) */
static int vdi_slip(const sl_dutycycle_t *dc, sl_sizing_t *s, const circle_t *cc, sl_bolt_result_t *r, sl_diag_t *diag)
{
    const sl_bearing_t *b = s->bearing;
    const sl_bolt_joint_t *j = &cc->c.vdi;
    double fr = 0.0, t = 0.0;
    int unknown = 0;
    for (size_t c = 0; c < s->n_cycles; c++) {
        const sl_cycle_sizing_t *cs = &s->cycle[c];
        if (!cs->in_duty)
            continue;
        fr = fmax(fr, cs->fr_max);
        t = fmax(t, cs->torque_max);
        unknown |= cs->torque_unknown;
    }
    for (size_t u = 0; u < dc->duty.n_uses; u++) { /* the spectra's rows (no torque known for them) */
        if (dc->duty.use[u].cycle != (size_t)-1 || dc->duty.use[u].spectrum >= dc->n_spectra)
            continue;
        const sl_spectrum_t *sp = &dc->spectrum[dc->duty.use[u].spectrum];
        for (size_t k = 0; k < sp->n_rows; k++)
            fr = fmax(fr, fabs(sp->row[k].fr));
    }
    fr = fmax(fr, s->acc->loadcase_fr_max);
    *(cc->k ? &s->bolt2_fr : &s->bolt_fr) = fr;
    *(cc->k ? &s->bolt2_torque : &s->bolt_torque) = t; /* the turning torque passes through both joints */
    if (unknown) {
        sizing_bolt_not_verified(s, cc, SL_CHECK_BOLT_SLIP, "bolt slip (Fr and turning torque, VDI 2230)",
                                 "the slew torque of every working cycle (a measured cycle without Q1)", "N");
        return SL_OK;
    }
    if (duty_cycles(s) == 0) { /* spectra only: no working cycle gives the turning torque */
        sizing_bolt_not_verified(s, cc, SL_CHECK_BOLT_SLIP, "bolt slip (Fr and turning torque, VDI 2230)",
                                 "the slew torque of a working cycle in the duty (a spectrum row holds none)", "N");
        return SL_OK;
    }
    double fq = (fr + 2.0 * t / j->circle) / j->count;     /* per bolt, the bound |Fr/n| + 2 T/(n Db) */
    double fa_work = fmax(cc->k ? s->bolt2_force_max : s->bolt_force_max, 0.0);
    if (dc->n_loadcases)
        fa_work = fmax(fa_work, cc->k ? s->acc->loadcase_bolt2_work : s->acc->loadcase_bolt_work);
    sl_bolt_result_t w; /* F_KR,min at the working F_A,max (VDI 2230 R12) */
    int st = sl_bolt_check(j, 0.0, fa_work, &w, diag);
    if (st == SL_OK)
        st = sl_bolt_slip(j, fq, &w, diag);
    if (st != SL_OK)
        return st;
    r->fq = w.fq;
    r->fkq_required = w.fkq_required;
    r->slip_ratio = w.slip_ratio;
    char basis[256];
    snprintf(basis, sizeof basis, "VDI 2230 R12 [S]: working loads: F_Q = (Fr %.1f kN + 2 T %.1f kN m / Db) / n = "
             "%.2f kN, F_KQerf = F_Q / (q_F mu_T %.2f) = %.1f kN, S_G %.2g against F_KR,min %.1f kN at FA,max %.1f kN%s",
             fr * 1e-3, t * 1e-3, fq * 1e-3, j->mu_interface, w.fkq_required * 1e-3,
             j->slip_safety > 0.0 ? j->slip_safety : 1.8, w.fkr * 1e-3, fa_work * 1e-3,
             b->friction > 0.0 ? "" : " (T: Q1 alone, no friction=)");
    sizing_circle_check(s, cc, SL_CHECK_BOLT_SLIP, "bolt slip (Fr and turning torque, VDI 2230)", w.fkq_required *
                     (j->slip_safety > 0.0 ? j->slip_safety : 1.8), w.fkr, "N", w.slip_ratio, basis);
    return SL_OK;
}

/* VDI 2230 Part 1 for the fixing bolts (bolt.h): the working stress and the residual clamp load
 * at the largest external load per bolt of the cycles, spectra and load cases (each times its
 * required safety), the endurance of the cycles' bolt load spectrum */
static int vdi_checks(const sl_dutycycle_t *dc, sl_sizing_t *s, const circle_t *cc, sl_diag_t *diag)
{
    char why[256]; /* an inner failure's message (inner_message) */
    const sl_bearing_t *b = s->bearing;
    const sl_bolt_joint_t *j = &cc->c.vdi;
    double fmax_ = (cc->k ? s->bolt2_force_max : s->bolt_force_max) * dc->duty.application_factor, fmin = INFINITY;
    for (size_t c = 0; c < s->n_cycles; c++) {
        double f = cc->k ? s->cycle[c].bolt2_force_min : s->cycle[c].bolt_force_min;
        if (s->cycle[c].in_duty && f < fmin)
            fmin = f;
    }
    double lc_max = cc->k ? s->acc->loadcase_bolt2_max : s->acc->loadcase_bolt_max;
    if (dc->n_loadcases && lc_max > fmax_) /* loadcase_checks ran before */
        fmax_ = lc_max;
    if (!isfinite(fmin) || fmin > fmax_)
        fmin = 0.0;
    sl_bolt_result_t r;
    int st = sl_bolt_check(j, fmin > 0.0 ? fmin : 0.0, fmax_ > 0.0 ? fmax_ : 0.0, &r, diag);
    if (st != SL_OK)
        return sl_diag_set(diag, st, dc->path, 0, "sizing of bearing '%s': VDI 2230: %.200s", b->name,
                           sizing_inner_message(diag, why, sizeof why));
    char basis[256];
    snprintf(basis, sizeof basis, "VDI 2230 R8 [S]: sigma_red = sqrt(sigma_z^2 + 3 (0.5 tau)^2) at FM,zul + Phi FA,max "
             "(FA,max %.1f kN: the largest bolt load times its required safety) against Rp0.2 %.0f MPa",
             fmax_ * 1e-3, r.rp02 * 1e-6);
    sizing_circle_check(s, cc, SL_CHECK_BOLT_WORKING_STRESS, "bolt working stress (VDI 2230)", r.sigma_red, r.rp02, "Pa",
                     r.working_ratio, basis);
    snprintf(basis, sizeof basis, "VDI 2230 R5 [S]: F_KR = FM,min - (1 - Phi) FA,max - FZ = %.1f kN against "
             "FK,erf %.1f kN (FM,min = FM,zul / alphaA)%s", r.fkr * 1e-3, j->clamp_required * 1e-3,
             r.opens ? "; the joint opens" : "");
    double need = j->clamp_required, util = r.fkr > 0.0 ? need / r.fkr : INFINITY;
    sizing_circle_check(s, cc, SL_CHECK_BOLT_CLAMP_LOAD, "bolt residual clamp load (VDI 2230)", r.fkr, need, "N",
                     need > 0.0 || r.fkr <= 0.0 ? util : 0.0, basis);
    char note[160], fatigue[384];
    sizing_spectra_note(dc, "the bolt load", note, sizeof note);
    snprintf(fatigue, sizeof fatigue, "VDI 2230 R9 [S]: the rainflow spectrum of Phi FA / As against sigma_ASV = %.1f MPa "
             "at 2e6 cycles, Palmgren-Miner over the target life%.90s%s", r.sigma_as * 1e-6,
             s->bolt_flexible[cc->k] ? FLEXIBLE_FATIGUE_BASIS : "", note);
    double damage = 0.0;
    for (size_t c = 0; c < s->n_cycles; c++)
        damage += (cc->k ? s->cycle[c].vdi2_damage : s->cycle[c].vdi_damage) * sl_sizing_cycles_per_hour(dc, c) * dc->duty.target_hours;
    if (duty_cycles(s) == 0) /* spectra only: no load sequence, no rainflow cycle (VDI 2230 R9 needs one) */
        sizing_bolt_not_verified(s, cc, SL_CHECK_BOLT_ENDURANCE, "bolt endurance (VDI 2230)", spectra_only_fatigue, "");
    else
        sizing_circle_check(s, cc, SL_CHECK_BOLT_ENDURANCE, "bolt endurance (VDI 2230)", damage, 1.0, "", damage, fatigue);
    vdi_pressure_engagement(s, cc, &r);
    st = vdi_slip(dc, s, cc, &r, diag);
    if (cc->k) {
        s->has_bolt2_result = 1;
        s->bolt2 = r;
        s->bolt2_fa_max = fmax(fmax_, 0.0);
    } else {
        s->has_bolt_result = 1;
        s->bolt = r;
        s->bolt_fa_max = fmax(fmax_, 0.0);
    }
    return st;
}

/* the checks of bolt circle k (circle_t): the most loaded bolt against its permissible force, and
 * VDI 2230 (or the EN 1993-1-9 damage and VDI 2230 not verified without its data) */
int sizing_circle_checks(const sl_dutycycle_t *dc, sl_sizing_t *s, int k, const sl_spectrum_t *bolt_sp, size_t bolt_row,
                                sl_diag_t *diag)
{
    circle_t cc;
    sizing_circle_init(s->bearing, k, &cc);
    double fmax_ = k ? s->bolt2_force_max : s->bolt_force_max;
    size_t worst = s->bolt_flexible[k] ? s->acc->bolt_flexible_cycle[k] : 0;
    for (size_t i = 0; !s->bolt_flexible[k] && i < s->n_cycles; i++)
        if ((k ? s->cycle[i].bolt2_force_max : s->cycle[i].bolt_force_max) == fmax_)
            worst = i;
    const sl_cycle_sizing_t *cs = &s->cycle[worst];
    if (cc.c.limit > 0.0) {
        sl_check_t *c = sizing_circle_check(s, &cc, SL_CHECK_BOLT_FORCE, "bolt force", fmax_, cc.c.limit, "N",
                                            fmax_ / cc.c.limit, s->bolt_flexible[k] ? FLEXIBLE_BOLT_BASIS
                                                                : "most loaded bolt of a rigid ring: 4 M / (n Db) - Fa / n");
        if (c && bolt_sp) {
            const sl_spectrum_row_t *r = &bolt_sp->row[bolt_row];
            snprintf(c->where, sizeof c->where, "spectrum '%s', row %zu", bolt_sp->name, bolt_row + 1);
            snprintf(c->source, sizeof c->source, "spectrum '%s', row %zu", bolt_sp->name, bolt_row + 1);
            sizing_loads(c, r->fa, r->fr, r->m, 1.0);
        } else if (c && k) {
            sizing_where(c, dc, worst, cs->bolt2_phase, cs->bolt2_sample, cs->bolt2_time);
            sizing_loads(c, cs->bolt2_fa, cs->bolt2_fr, cs->bolt2_m, 1.0);
        } else if (c) {
            sizing_where(c, dc, worst, cs->bolt_phase, cs->bolt_sample, cs->bolt_time);
            sizing_loads(c, cs->bolt_fa, cs->bolt_fr, cs->bolt_m, 1.0);
        }
    }
    if (cc.c.has_vdi)
        return vdi_checks(dc, s, &cc, diag);
    const char *needs = cc.c.vdi_missing ? cc.c.vdi_missing : "the bolts' property class";
    sizing_bolt_not_verified(s, &cc, SL_CHECK_BOLT_WORKING_STRESS, "bolt working stress (VDI 2230)", needs, "Pa");
    sizing_bolt_not_verified(s, &cc, SL_CHECK_BOLT_CLAMP_LOAD, "bolt residual clamp load (VDI 2230)", needs, "N");
    sizing_bolt_not_verified(s, &cc, SL_CHECK_BOLT_SLIP, "bolt slip (Fr and turning torque, VDI 2230)", needs, "N");
    double life = k ? s->bolt2_damage_life : s->bolt_damage_life;
    char basis[384], note[160];
    sizing_spectra_note(dc, "the bolt load", note, sizeof note);
    snprintf(basis, sizeof basis, "Palmgren-Miner over the target life, EN 1993-1-9 category 50 (bolts in tension)%s%s",
             s->bolt_flexible[k] ? FLEXIBLE_FATIGUE_BASIS : "", note);
    if (duty_cycles(s) == 0) /* spectra only: no load sequence, no rainflow cycle: the damage is not known */
        sizing_bolt_not_verified(s, &cc, SL_CHECK_BOLT_FATIGUE_DAMAGE, "bolt fatigue damage", spectra_only_fatigue, "");
    else
        sizing_circle_check(s, &cc, SL_CHECK_BOLT_FATIGUE_DAMAGE, "bolt fatigue damage", life, 1.0, "", life, basis);
    return SL_OK;
}

/* the flexible bolts: each cycle's bolt-governing sample solved on the flexible rings, the
 * largest into s->bolt_force_max (bolt2_force_max) in place of the rigid ring's */
int sizing_cycles_flexible_bolts(const sl_dutycycle_t *dc, sl_sizing_t *s, sl_flexible_bolts_t *fb, sl_diag_t *diag)
{
    char why[256];
    for (int k = 0; k < 2; k++) {
        s->bolt_flexible[k] = fb->on[k];
        s->bolt_rigid_max[k] = k ? s->bolt2_force_max : s->bolt_force_max;
        if (!fb->on[k])
            continue;
        double best = -INFINITY;
        for (size_t c = 0; c < s->n_cycles; c++) {
            const sl_cycle_sizing_t *cs = &s->cycle[c];
            if (!cs->in_duty || !isfinite(k ? cs->bolt2_force_max : cs->bolt_force_max))
                continue;
            double f;
            double fs = dc->duty.application_factor;
            int st = k ? sl_flexible_bolts_force(fb, s, k, cs->bolt2_fa, cs->bolt2_fr, cs->bolt2_m, fs, &f, diag)
                       : sl_flexible_bolts_force(fb, s, k, cs->bolt_fa, cs->bolt_fr, cs->bolt_m, fs, &f, diag);
            if (st != SL_OK)
                return sl_diag_set(diag, st, dc->path, 0, "sizing of bearing '%s': cycle '%s': the bolts on the "
                                   "flexible rings: %.200s", s->bearing->name, dc->cycle[c].name,
                                   sizing_inner_message(diag, why, sizeof why));
            if (f > best) {
                best = f;
                s->acc->bolt_flexible_cycle[k] = c;
            }
        }
        *(k ? &s->bolt2_force_max : &s->bolt_force_max) = best;
    }
    return SL_OK;
}

/* where circle k's mounting face lifts at the governing bolt load (ring.h sl_ring_lift_off, on a
 * condensed ring's bolt block sl_ring_condensed_lift_off): with VDI 2230 data the opening force
 * (FM,min - FZ) / (1 - Phi) of R5; the note says where, and on a bolt block that an open face's
 * redistribution is not verified */
static int flexible_lift_off(sl_sizing_t *s, const sl_flexible_bolts_t *fb, int k, sl_diag_t *diag)
{
    sl_bearing_bolts_t c;
    sl_bearing_bolts_of(s->bearing, k, &c);
    const char *ring = k ? s->bearing->bolts2.ring : s->bearing->bolt_ring;
    if (!c.has_vdi || !(fb->top_factor[k] > 0.0)) {
        sl_sizing_notef(s, "with this structure: the %.5s ring's face lift-off not verified (it needs the "
                 "bolts' preload: VDI 2230 data)", ring);
        return SL_OK;
    }
    sl_bolt_result_t r;
    int st = sl_bolt_check(&c.vdi, 0.0, 0.0, &r, diag);
    if (st != SL_OK)
        return st;
    double open = r.phi_clamp < 1.0 ? (r.fm_min - r.fz) / (1.0 - r.phi_clamp) : INFINITY; /* F_KR = 0, VDI 2230 R5 */
    sl_flexible_lift_t lift;
    st = sl_flexible_bolts_lift_off(fb, s, k, isfinite(open) ? open : 1e300, r.phi_clamp, &lift, diag);
    if (st != SL_OK)
        return st;
    s->bolt_lift_known[k] = 1;
    s->bolt_lift_arc[k] = lift.arc;
    s->bolt_lift_span[k] = lift.span;
    s->bolt_lift_centre[k] = lift.centre;
    s->bolt_lift_open[k] = open;
    s->bolt_lift_force[k] = lift.force;
    s->bolt_lift_force_linear[k] = lift.force_linear;
    s->bolt_lift_iterated[k] = lift.iterated;
    s->bolt_lift_block[k] = lift.block;
    if (lift.arc > 0.0)
        sl_sizing_notef(s, "with this structure: the %.5s ring's face lifts off over %.0f deg (longest run %.0f "
                 "deg, about %.0f deg from the pressed side) at the bolts' governing load x %.3g: bolt force up to %.4g kN "
                 "over the opening (FM,min - FZ)/(1 - Phi) %.4g kN", ring,
                 lift.arc * 180.0 / SL_PI, lift.span * 180.0 / SL_PI, lift.centre * 180.0 / SL_PI, fb->top_factor[k],
                 lift.force * 1e-3, open * 1e-3);
    else
        sl_sizing_notef(s, "with this structure: the %.5s ring's face stays closed all round at the bolts' "
                 "governing load x %.3g: bolt force up to %.4g kN under the opening (FM,min - FZ)/(1 - Phi) %.4g kN", ring,
                 fb->top_factor[k], lift.force * 1e-3, open * 1e-3);
    if (lift.block && lift.arc > 0.0)
        sl_sizing_notef(s, "with this structure: the %.5s ring's open face from its condensed matrix's bolt "
                 "block, the FE model's linear statics: the bolts' redistribution after opening not verified (it needs "
                 "the face in compression only)", ring);
    if (lift.iterated) {
        sl_sizing_notef(s, "with this structure: the %.5s ring's open face in compression only (ring.h "
                 "sl_ring_bolt_forces_open, %d passes, the open arc's bolts alone at Phi %.3g): the most loaded bolt %.4g "
                 "kN, the linear support's %.4g kN", ring, lift.iterations, r.phi_clamp, lift.force * 1e-3,
                 lift.force_linear * 1e-3);
    }
    return SL_OK;
}

/* the note of the flexible bolts: the largest force against the rigid ring's, and the face's lift-off */
int sizing_flexible_bolts_note(sl_sizing_t *s, const sl_flexible_bolts_t *fb, sl_diag_t *diag)
{
    const sl_flexible_rings_t *rs = fb->fr;
    for (int k = 0; k < 2 && rs; k++) { /* a circle on a condensed ring without its bolt block: the rigid ring's force */
        if (!rs->level2[k] || rs->block[k])
            continue;
        int b = rs->rings[rs->ring[k]].bolt_nodes;
        if (b)
            sl_sizing_notef(s, "with this structure: the %s ring's bolts from the rigid ring's 4 M / (n Db) - "
                     "Fa / n: its condensed matrix's bolt block has %d bolts, the circle %d", rs->ring[k] ? "outer" : "inner",
                     b, rs->count[k]);
        else
            sl_sizing_notef(s, "with this structure: the %s ring's bolts from the rigid ring's 4 M / (n Db) - "
                     "Fa / n: its condensed matrix has no bolt block (its bolts inside the matrix)",
                     rs->ring[k] ? "outer" : "inner");
    }
    for (int k = 0; k < 2; k++) {
        if (!fb->on[k])
            continue;
        double f = k ? s->bolt2_force_max : s->bolt_force_max, r = s->bolt_rigid_max[k];
        sl_sizing_notef(s, "with this structure: the %s ring's bolts on the flexible ring (ring.h): the most "
                 "loaded %.4g kN, %.3g x the rigid ring's %.4g kN (%d orientations; the bolt fatigue on the flexible "
                 "rings too)%s", k ? s->bearing->bolts2.ring : s->bearing->bolt_ring, f * 1e-3, r > 0.0 ? f / r : 1.0,
                 r * 1e-3, fb->turns, rs->block[k] ? "; from its condensed matrix's bolt block" : "");
        int st = flexible_lift_off(s, fb, k, diag);
        if (st != SL_OK)
            return st;
    }
    return SL_OK;
}
