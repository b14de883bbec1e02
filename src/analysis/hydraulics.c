/* SPDX-License-Identifier: Apache-2.0 */
/* hydraulics.c — cylinder length, lever arm, force and pressures from the drive torques
 * (hydraulics.h). */
#include "hydraulics.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "base.h"

void sl_cylinder_pressures(const sl_cylinder_t *cy, double force, double *p_piston, double *p_rod)
{
    double n = (double)cy->count;
    *p_piston = force > 0.0 ? force / (n * sl_cylinder_piston_area(cy)) : 0.0; /* p = F / A, piston side */
    *p_rod = force < 0.0 ? -force / (n * sl_cylinder_annulus_area(cy)) : 0.0;   /* p = -F / A_annulus, rod side */
}

/* ---- over the cycles ---------------------------------------------------------------------- */

static void peak_put(sl_hyd_peak_t *p, int first, int larger, double v, size_t c, const sl_ringload_sample_t *x)
{
    if (first || (larger ? v > p->value : v < p->value))
        *p = (sl_hyd_peak_t){v, c, x->info.phase, x->index, x->info.t};
}

int sl_hydraulics_begin(const sl_dutycycle_t *dc, size_t trace_buckets, sl_hydraulics_t *h, sl_diag_t *diag)
{
    memset(h, 0, sizeof *h);
    h->pass = 1;
    h->n_cylinders = dc->n_cylinders;
    if (dc->n_cylinders == 0 || dc->n_cycles == 0)
        return SL_OK;
    h->trace = calloc(dc->n_cycles, sizeof *h->trace);
    if (!h->trace)
        return sl_diag_set(diag, SL_ENOMEM, dc->path, 0, "cylinders: out of memory");
    h->n_cycles = dc->n_cycles;
    for (size_t c = 0; c < dc->n_cycles; c++) { /* every cycle: a failing cylinder may be in any of them */
        if (!sl_hydraulics_takes(dc, c))
            continue;
        if (sl_trace_init_buckets(&h->trace[c], dc->n_cylinders * SL_HYD_COLUMNS,
                                  sl_cycle_sample_count(&dc->cycle[c]), trace_buckets) != SL_OK)
            return sl_diag_set(diag, SL_ENOMEM, dc->path, 0, "cylinders: out of memory");
    }
    return SL_OK;
}

int sl_hydraulics_takes(const sl_dutycycle_t *dc, size_t c)
{
    return dc->n_cylinders > 0 && !(dc->measured && dc->measured[c].present);
}

int sl_cylinder_at(const sl_machine_t *mc, const sl_cylinder_t *cy, const sl_ringload_sample_t *x,
                   double v[SL_HYD_COLUMNS], double *dl_dq)
{
    double len, rate, f, pp, pr;
    sl_cylinder_geometry(mc, cy, x->q[cy->body], &len, &rate);
    v[SL_HYD_LENGTH] = len;
    if (dl_dq)
        *dl_dq = rate;
    if (sl_cylinder_force(rate, x->joint_force[cy->body], &f) != SL_OK) {
        v[SL_HYD_FORCE] = v[SL_HYD_P_PISTON] = v[SL_HYD_P_ROD] = NAN; /* a dead centre: no finite force */
        return SL_EINVAL;
    }
    sl_cylinder_pressures(cy, f, &pp, &pr);
    v[SL_HYD_FORCE] = f;
    v[SL_HYD_P_PISTON] = pp;
    v[SL_HYD_P_ROD] = pr;
    return SL_OK;
}

int sl_hydraulics_sample(sl_hydraulics_t *h, const sl_dutycycle_t *dc, size_t c, const sl_ringload_sample_t *x,
                         sl_diag_t *diag)
{
    int first = !h->seen;
    h->seen = 1;
    for (size_t j = 0; j < dc->n_cylinders; j++) {
        const sl_cylinder_t *cy = &dc->cylinder[j];
        double v[SL_HYD_COLUMNS], rate;
        if (sl_cylinder_at(&dc->machine, cy, x, v, &rate) != SL_OK)
            return sl_diag_set(diag, SL_EINVAL, dc->path, 0, "cylinder '%s': at a dead centre in cycle '%s' at "
                               "t = %.3f s (lever arm %.3g m below %g m): no finite force drives the joint of '%s' "
                               "there; check the pins", cy->name, dc->cycle[c].name, x->info.t, fabs(rate),
                               SL_CYLINDER_DEAD_CENTRE, dc->machine.body[cy->body].name);
        double f = v[SL_HYD_FORCE], pp = v[SL_HYD_P_PISTON], pr = v[SL_HYD_P_ROD], len = v[SL_HYD_LENGTH];
        peak_put(&h->force_max[j], first, 1, f, c, x);
        peak_put(&h->force_min[j], first, 0, f, c, x);
        peak_put(&h->p_piston[j], first, 1, pp, c, x);
        peak_put(&h->p_rod[j], first, 1, pr, c, x);
        peak_put(&h->length_min[j], first, 0, len, c, x);
        peak_put(&h->length_max[j], first, 1, len, c, x);
        if (cy->max_length > 0.0 && (len < cy->min_length || len > cy->max_length))
            h->beyond_stroke[j]++;
        sl_trace_t *t = &h->trace[c];
        for (size_t k = 0; t->b && k < SL_HYD_COLUMNS; k++) /* every cycle the cylinders take is traced */
            sl_trace_add(t, j * SL_HYD_COLUMNS + k, x->index, x->info.t, v[k]);
    }
    return SL_OK;
}

/* the names of the cycles the cylinders do not take (measured: no joint motion), quoted, into buf */
static size_t measured_cycles(const sl_dutycycle_t *dc, char *buf, size_t size)
{
    size_t n = 0;
    buf[0] = '\0';
    for (size_t c = 0; c < dc->n_cycles; c++) {
        if (sl_hydraulics_takes(dc, c))
            continue;
        size_t l = strlen(buf);
        snprintf(buf + l, size - l, "%s'%s'", n ? ", " : "", dc->cycle[c].name);
        n++;
    }
    return n;
}

/* cylinder j's check when no cycle has joint motion: not verified, never a pass (sizing.h) */
static void make_not_verified(const sl_dutycycle_t *dc, sl_hydraulics_t *h, sl_check_t *c)
{
    char names[128];
    size_t n = measured_cycles(dc, names, sizeof names);
    c->value = c->limit = c->utilisation = NAN;
    c->not_verified = 1;
    c->pass = 0;
    snprintf(c->basis, sizeof c->basis, "not verified: no cycle with joint motion: the cylinder forces are not "
             "known (measured cycle%s %s: needs a computed cycle)", n == 1 ? "" : "s", names);
    h->n_not_verified++;
}

/* the check of cylinder j: the larger side's peak pressure against the relief pressure */
static void make_check(const sl_dutycycle_t *dc, sl_hydraulics_t *h, size_t j)
{
    const sl_cylinder_t *cy = &dc->cylinder[j];
    sl_check_t *c = &h->check[h->n_checks++];
    memset(c, 0, sizeof *c);
    int rod = h->p_rod[j].value > h->p_piston[j].value;
    const sl_hyd_peak_t *pk = rod ? &h->p_rod[j] : &h->p_piston[j];
    snprintf(c->id, sizeof c->id, "%s", SL_CHECK_CYLINDER_PRESSURE);
    snprintf(c->name, sizeof c->name, "cylinder_pressure_%s", cy->name);
    snprintf(c->unit, sizeof c->unit, "Pa");
    c->factor = 1.0;
    if (!h->seen) {
        make_not_verified(dc, h, c);
        return;
    }
    c->value = pk->value;
    c->limit = cy->relief_pressure;
    c->utilisation = pk->value / cy->relief_pressure;
    c->pass = c->utilisation <= 1.0;
    snprintf(c->basis, sizeof c->basis, "%s side: p = %s / (%u A%s), F = Q%zu / (dL/dq%zu) (virtual work)",
             rod ? "rod" : "piston", rod ? "-F" : "F", cy->count, rod ? "_annulus" : "_piston", cy->body + 1,
             cy->body + 1);
    char names[128];
    size_t n = measured_cycles(dc, names, sizeof names), l = strlen(c->basis);
    if (n > 0) /* a mixed case: the peaks are the computed cycles' alone */
        snprintf(c->basis + l, sizeof c->basis - l, "; not in it: measured cycle%s %s (no joint motion)",
                 n == 1 ? "" : "s", names);
    const sl_cycle_t *cyc = &dc->cycle[pk->cycle];
    snprintf(c->where, sizeof c->where, "%s / %s, t = %.2f s", cyc->name, cyc->phase[pk->phase].name, pk->time);
    snprintf(c->source, sizeof c->source, "cycle '%s' / %s, t = %.2f s", cyc->name, cyc->phase[pk->phase].name,
             pk->time);
    c->at_sample = 1;
    c->cycle = pk->cycle;
    c->phase = pk->phase;
    c->sample = pk->sample;
    c->time = pk->time;
    if (!c->pass)
        h->pass = 0;
}

/* no sample: no peak is known (NAN, never 0) */
static void peaks_unknown(sl_hydraulics_t *h, size_t j)
{
    sl_hyd_peak_t *p[] = {&h->force_max[j], &h->force_min[j], &h->p_piston[j], &h->p_rod[j], &h->length_min[j],
                          &h->length_max[j]};
    for (size_t k = 0; k < sizeof p / sizeof p[0]; k++)
        p[k]->value = NAN;
}

void sl_hydraulics_end(const sl_dutycycle_t *dc, sl_hydraulics_t *h)
{
    h->n_checks = 0;
    h->n_not_verified = 0;
    for (size_t j = 0; j < dc->n_cylinders && dc->n_cycles > 0; j++) {
        make_check(dc, h, j);
        if (!h->seen)
            peaks_unknown(h, j);
    }
}

typedef struct {
    const sl_dutycycle_t *dc;
    sl_hydraulics_t *h;
    size_t c;
    sl_diag_t *diag;
} pass_t;

static int pass_sample(void *ctx, const sl_ringload_sample_t *x)
{
    pass_t *p = ctx;
    return sl_hydraulics_sample(p->h, p->dc, p->c, x, p->diag);
}

int sl_hydraulics_compute(const sl_dutycycle_t *dc, sl_hydraulics_t *h, sl_diag_t *diag)
{
    int st = sl_hydraulics_begin(dc, 0, h, diag);
    if (st != SL_OK || dc->n_cylinders == 0 || dc->n_cycles == 0)
        return st;
    sl_ringload_t *w = sl_ringload_new(&dc->machine, diag);
    if (!w)
        return diag && diag->status ? (int)diag->status : SL_EINTERNAL;
    for (size_t c = 0; st == SL_OK && c < dc->n_cycles; c++) {
        if (!sl_hydraulics_takes(dc, c))
            continue; /* a measured history holds no joint motion for the pins: its cylinders are not computed */
        pass_t p = {.dc = dc, .h = h, .c = c, .diag = diag};
        st = sl_ringload_run(w, &dc->cycle[c], pass_sample, &p, diag);
    }
    sl_ringload_free(w);
    if (st == SL_OK)
        sl_hydraulics_end(dc, h);
    return st;
}

void sl_hydraulics_clear(sl_hydraulics_t *h)
{
    for (size_t c = 0; h->trace && c < h->n_cycles; c++)
        sl_trace_clear(&h->trace[c]);
    free(h->trace);
    memset(h, 0, sizeof *h);
}
