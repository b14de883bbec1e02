/* SPDX-License-Identifier: Apache-2.0 */
/* sizing_life.c — the life checks of a candidate: a_ISO from the lubricant (ISO 281), the rating
 * life over cycles and spectra (Palmgren-Miner), NREL DG03's oscillating life, the maker's
 * service-life curve. */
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

/* kappa, e_C and a_ISO over the duty; a_ISO enters the life unless the film is boundary */
static void lube_figures(const sl_dutycycle_t *dc, sl_sizing_t *s)
{
    sl_lube_sizing_t *lu = &s->lube;
    const sl_bearing_t *b = s->bearing;
    if (!dc->has_lubricant) {
        s->a_iso = 1.0;
        sl_sizing_notef(s, "%s", "a_ISO = 1: no <lubricant> given; the life is the basic rating life with a1 only");
        return;
    }
    const sl_lubricant_t *l = &dc->lubricant;
    int ball = sl_bearing_is_ball(b->type);
    double rev_h = 0.0, slew_h = 0.0, q_max = 0.0, t_q = l->temperature, nu_roll = 0.0, roll = 0.0;
    for (size_t c = 0; c < s->n_cycles; c++) {
        double w = sl_sizing_cycles_per_hour(dc, c);
        rev_h += w * s->cycle[c].revolutions;
        slew_h += w * s->cycle[c].slewing_time / 3600.0;
        nu_roll += w * s->cycle[c].viscosity_rolling;
        roll += w * s->cycle[c].rolling_angle;
        if (w > 0.0 && s->cycle[c].ball_load_turning > q_max) {
            q_max = s->cycle[c].ball_load_turning;
            t_q = s->cycle[c].load_temperature;
        }
    }
    lu->present = 1;
    lu->n_effective = slew_h > 0.0 ? rev_h / slew_h / 60.0 : 0.0; /* r/min while turning */
    lu->nu = roll > 0.0 ? nu_roll / roll : sl_lube_viscosity(l, l->temperature); /* rolling-weighted */
    lu->nu1 = sl_lube_rated_viscosity(lu->n_effective, b->pitch_diameter * 1e3);
    lu->kappa = isfinite(lu->nu1) ? lu->nu / lu->nu1 : 0.0;
    lu->boundary = lu->kappa < 0.1;
    lu->ec = sl_lube_ec(l, lu->kappa, b->pitch_diameter * 1e3);
    /* the film at the effective speed under the largest ball load while the ring turns */
    sl_film_t film = {0.0, 0.0, 0.0};
    lu->has_film = b->has_geometry && lu->n_effective > 0.0;
    if (lu->has_film)
    {
        sl_lubricant_t lt = *l;
        lt.temperature = t_q;
        film = sizing_element_film(&lt, b, q_max, sizing_entrainment_speed(b, lu->n_effective * 2.0 * SL_PI / 60.0));
    }
    if (b->has_geometry && !sl_bearing_is_ball(b->type))
        sl_sizing_notef(s, "%s", "roller film: the Dowson-Toyoda central film stands for h_min (no sourced minimum-film "
                             "formula for line contact [U])");
    lu->ball_load = q_max;
    lu->h_min = film.h_min;
    lu->lambda_min = film.lambda;
    double divisor = l->thrust_a_iso ? (ball ? 3.0 : 2.5) : 1.0; /* thrust form of ISO 281 [S] */
    lu->x_divisor = divisor;
    lu->x = s->equivalent_load > 0.0 ? lu->ec * s->ratings.cu / (divisor * s->equivalent_load) : 0.0;
    lu->kappa_clamped = sl_lube_kappa_clamp(lu->kappa);
    lu->a_iso_at_kappa = sl_lube_a_iso(ball, lu->kappa, lu->x, l->a_iso_cap);
    lu->relubrication_hours = sl_lube_relubrication_hours(l, ball, lu->relubrication_basis,
                                                          sizeof lu->relubrication_basis);
    lu->grease_per_interval = b->free_volume > 0.0 ? l->refill_fraction * b->free_volume : 0.0;
    static const double xs[SL_LUBE_CURVE_X] = {0.01, 0.05, 0.2, 1.0};
    for (int k = 0; k < SL_LUBE_CURVE_T; k++) {
        lu->curve_t[k] = 10.0 + 2.5 * k;
        lu->curve_nu[k] = sl_lube_viscosity(l, lu->curve_t[k]); /* ASTM D341 */
    }
    for (int j = 0; j < SL_LUBE_CURVE_X; j++)
        lu->curve_x[j] = xs[j];
    for (int i = 0; i < SL_LUBE_CURVE_KAPPA; i++) {
        lu->curve_kappa[i] = 0.1 + 3.9 * i / 79.0;
        for (int j = 0; j < SL_LUBE_CURVE_X; j++)
            lu->curve_a_iso[j][i] = sl_lube_a_iso(ball, lu->curve_kappa[i], xs[j], l->a_iso_cap); /* ISO 281 */
    }
    if (lu->boundary) { /* ISO 281 9.3.3.4 stops at kappa = 0.1: worse lubrication never lasts longer */
        s->a_iso = fmin(lu->a_iso_at_kappa, 1.0);
        sl_sizing_notef(s, "%s", "kappa < 0.1 (boundary lubrication, slow slewing): outside ISO 281; a_ISO is taken at "
                             "kappa = 0.1 and never above 1 (conservative)");
    } else {
        s->a_iso = lu->a_iso_at_kappa;
    }
}

/* the life exponent in words: 3 (balls) or 10/3 (rollers), ISO 281 */
static const char *exponent_text(const sl_bearing_t *b)
{
    return sl_bearing_is_ball(b->type) ? "3" : "10/3";
}

/* the spectra of the duty: revolutions per hour and the integral P^p of their rows (the DG03
 * dynamic load); and their service-life damage per hour */
static int spectra_life(const sl_dutycycle_t *dc, sl_sizing_t *s, double *rev_h, double *sum, double *service_h,
                        sl_diag_t *diag)
{
    char why[256]; /* an inner failure's message (inner_message) */
    const sl_bearing_t *b = s->bearing;
    double p = s->ratings.life_exponent;
    for (size_t u = 0; u < dc->duty.n_uses; u++) {
        const sl_use_t *use = &dc->duty.use[u];
        if (use->cycle != (size_t)-1 || use->spectrum >= dc->n_spectra)
            continue; /* a cycle's use (dutycycle.h: a spectrum's has no cycle) */
        const sl_spectrum_t *sp = &dc->spectrum[use->spectrum];
        for (size_t r = 0; r < sp->n_rows; r++) {
            const sl_spectrum_row_t *row = &sp->row[r];
            double w = use->share * row->revolutions_per_hour; /* revolutions per operating hour */
            *rev_h += w;
            *sum += w * pow(sl_bearing_dynamic_load(b, row->fa, row->fr, row->m), p);
            if (dc->duty.life_basis != SL_LIFE_SERVICE_CURVE ||
                (sizing_rule_has_fr_limit(s) && !sl_bearing_rule_covers(&s->rule, row->fa, row->fr)))
                continue; /* outside the series' rule: no life is read (the series_rule check) */
            double life;
            int st = sl_bearing_service_revolutions(b, &s->rule, row->fa, row->fr, row->m, dc->duty.life_factor,
                                                    &life, diag);
            if (st != SL_OK)
                return sl_diag_set(diag, st, dc->path, 0, "sizing of bearing '%s': spectrum '%s' row %zu: %.200s",
                                   b->name, sp->name, r + 1, sizing_inner_message(diag, why, sizeof why));
            *service_h += w / life;
        }
    }
    return SL_OK;
}

/* the life by the maker's service-life curve: Palmgren-Miner over the cycles and spectra */
static void service_life_check(const sl_dutycycle_t *dc, sl_sizing_t *s, double spectra_damage_h)
{
    double damage_h = spectra_damage_h;
    for (size_t c = 0; c < s->n_cycles; c++)
        damage_h += sl_sizing_cycles_per_hour(dc, c) * s->cycle[c].service_damage;
    s->service_hours = damage_h > 0.0 ? 1.0 / damage_h : INFINITY;
    char basis[256];
    snprintf(basis, sizeof basis, "the maker's service-life curve (%.0f revolutions), each load times fL = %.3g on it, "
             "N (s / fL)^%s between curves [U], Palmgren-Miner over cycles and spectra; no a1, no a_ISO",
             s->bearing->service_revolutions, dc->duty.life_factor, exponent_text(s->bearing));
    sl_check_t *c = sizing_add_check(s, SL_CHECK_SERVICE_LIFE, "service life", s->service_hours, dc->duty.target_hours, "h",
                                     isfinite(s->service_hours) ? dc->duty.target_hours / s->service_hours : 0.0, basis);
    if (c)
        snprintf(c->where, sizeof c->where, "%.0f rev/h", s->revolutions_per_hour);
}

/* DG03's oscillating life from theta_e = 180 deg: an oscillation then rolls a full revolution or
 * more, it is rotation, and the life is the rotating one (ISO 281: L10 = (C/P)^p, the kinematic
 * revolutions); the oscillation formula's Z^0.033 (ball) would give Z^0.099 (the exponent 3) times
 * more [the cap: issue 23; DG03's own range of validity unread, U] */
static void dg03_cap(sl_sizing_t *s, double rev_h, double theta_deg)
{
    double p = s->ratings.life_exponent;
    double rotating = 1e6 * pow(s->ratings.ca / s->equivalent_load, p) / rev_h; /* ISO 281: L10 = (C/P)^p */
    if (!(rotating < s->l10_hours))
        return;
    sl_sizing_notef(s, "theta_e %.0f deg >= 180 deg: the DG03 life %.4g h is capped at the rotating life "
             "%.4g h (kinematic revolutions; an oscillation of 180 deg or more is rotation)", theta_deg,
             s->l10_hours, rotating);
    s->l10_hours = rotating;
    s->dg03_capped = 1;
}

int sizing_life_checks(const sl_dutycycle_t *dc, sl_sizing_t *s, sl_diag_t *diag)
{
    const sl_duty_t *duty = &dc->duty;
    double p = s->ratings.life_exponent, rev_h = 0.0, sum = 0.0, service_h = 0.0;
    for (size_t c = 0; c < s->n_cycles; c++) { /* Palmgren-Miner over the cycles of the duty */
        double w = sl_sizing_cycles_per_hour(dc, c) * s->cycle[c].revolutions;
        rev_h += w;
        sum += w * pow(s->cycle[c].equivalent_load, p);
    }
    int st = spectra_life(dc, s, &rev_h, &sum, &service_h, diag);
    if (st != SL_OK)
        return st;
    s->revolutions_per_hour = rev_h;
    s->equivalent_load = rev_h > 0.0 ? pow(sum / rev_h, 1.0 / p) : 0.0;
    s->a1 = sl_bearing_a1(duty->reliability);
    lube_figures(dc, s);
    for (size_t c = 0; c < s->n_cycles; c++) { /* each cycle alone, at its own rate */
        sl_cycle_sizing_t *cs = &s->cycle[c];
        double w = sl_sizing_cycles_per_hour(dc, c), share = 0.0;
        for (size_t u = 0; u < duty->n_uses; u++)
            if (duty->use[u].cycle == c)
                share += duty->use[u].share;
        double rate = share > 0.0 ? w / share * cs->revolutions : 0.0; /* revolutions per hour of this cycle */
        cs->l10_hours = rate > 0.0 && cs->equivalent_load > 0.0
                            ? 1e6 * pow(s->ratings.ca / cs->equivalent_load, p) / rate : INFINITY;
    }
    double osc_h = 0.0, theta_sum = 0.0;
    for (size_t c = 0; c < s->n_cycles; c++) {
        double w = sl_sizing_cycles_per_hour(dc, c) * s->cycle[c].oscillations;
        osc_h += w;
        theta_sum += w * s->cycle[c].mean_oscillation;
    }
    s->oscillations_per_hour = osc_h;
    s->mean_oscillation = osc_h > 0.0 ? theta_sum / osc_h : 0.0;
    if (duty->dg03_oscillations && osc_h > 0.0 && s->equivalent_load > 0.0 && s->mean_oscillation > 0.0) {
        /* NREL DG03 as implemented by frasere [S]: Ca,osc = Ca (180/theta_e)^(3/10) Z^0.033 (ball),
         * Ca (180/theta_e)^(2/9) Z^0.028 (roller); L10 in millions of oscillations */
        int ball = sl_bearing_is_ball(s->bearing->type);
        double z = s->bearing->elements_per_row; /* required with the option (sl_sizing_begin) */
        double theta_deg = s->mean_oscillation * 180.0 / SL_PI;
        double ca_osc = s->ratings.ca * (ball ? pow(180.0 / theta_deg, 0.3) * pow(z, 0.033)
                                              : pow(180.0 / theta_deg, 2.0 / 9.0) * pow(z, 0.028));
        s->l10_hours = 1e6 * pow(ca_osc / s->equivalent_load, p) / osc_h;
        sl_sizing_notef(s, "%s", "DG03 capacity correction (option): theta_e = the mean rainflow range of q1, end to end "
                             "(twice the amplitude), as MESYS reads Harris et al. 2009 [V: MESYS; DG03 unread]; as an "
                             "amplitude the life would be about 1.87 times longer");
        if (theta_deg >= 180.0 && rev_h > 0.0)
            dg03_cap(s, rev_h, theta_deg);
    } else if (rev_h > 0.0 && s->equivalent_load > 0.0) {
        double l10_rev = 1e6 * pow(s->ratings.ca / s->equivalent_load, p); /* ISO 281: L10 = (C/P)^p */
        s->l10_hours = l10_rev / rev_h;
    } else {
        s->l10_hours = INFINITY;
        sl_sizing_notef(s, "%s", "the ring does not turn in this duty: no rolling, the rating life does not apply");
    }
    int iso = duty->life_basis == SL_LIFE_ISO281; /* a_ISO only when chosen */
    s->a_iso_in_life = iso && dc->has_lubricant; /* without a lubricant a_ISO is 1: nothing enters */
    s->lnm_hours = s->a1 * (iso ? s->a_iso : 1.0) * s->l10_hours;
    /* ISO 281's names: L_n for the failure probability n = 100 - R (L10 at 90 %), m when modified by a_ISO */
    snprintf(s->rating_label, sizeof s->rating_label, "L%.3g%s", 100.0 - duty->reliability, s->a_iso_in_life ? "m" : "");
    char basis[256];
    int osc = duty->dg03_oscillations && !s->dg03_capped; /* the life in oscillations (DG03) or revolutions */
    const char *rule = !duty->dg03_oscillations ? "kinematic rule"
                       : s->dg03_capped        ? "DG03 option capped at the rotating life (theta_e >= 180 deg)"
                                               : "DG03 capacity correction";
    if (iso)
        snprintf(basis, sizeof basis, "%s = a1 a_ISO 10^6 (Ca/Pe)^%s / %s (a1 %.3g, a_ISO %.3g); Pe: DG03, "
                 "rolling-weighted; %s", s->rating_label, exponent_text(s->bearing), osc ? "oscillations per h" : "rev per h",
                 s->a1, s->a_iso, rule);
    else
        snprintf(basis, sizeof basis, "%s = a1 10^6 (Ca/Pe)^%s / %s (a1 %.3g; no a_ISO: the makers' rating "
                 "life); Pe: DG03, rolling-weighted; %s", s->rating_label, exponent_text(s->bearing),
                 osc ? "oscillations per h" : "rev per h", s->a1, rule);
    s->verdict_hours = s->lnm_hours;
    snprintf(s->verdict_label, sizeof s->verdict_label, "%s", s->rating_label);
    if (duty->life_basis == SL_LIFE_SERVICE_CURVE) { /* the maker's curve decides; L10 stays in the figures */
        service_life_check(dc, s, service_h);
        s->verdict_hours = s->service_hours;
        snprintf(s->verdict_label, sizeof s->verdict_label, "service life");
        return SL_OK;
    }
    sl_check_t *c = sizing_add_check(s, SL_CHECK_RATING_LIFE, "rating life", s->lnm_hours, duty->target_hours, "h",
                                     isfinite(s->lnm_hours) ? duty->target_hours / s->lnm_hours : 0.0, basis);
    if (c)
        snprintf(c->where, sizeof c->where, "%.0f rev/h, Pe = %.1f kN", rev_h, s->equivalent_load * 1e-3);
    return SL_OK;
}
