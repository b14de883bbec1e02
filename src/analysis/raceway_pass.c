/* SPDX-License-Identifier: Apache-2.0 */
/* raceway_pass.c — the raceway load distribution over the duty (raceway_pass.h). */
#include "raceway_pass.h"

#include "base.h"
#include "loadcase.h"

#include <limits.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static int has_edge(const sl_raceway_model_t *m)
{
    return m->g.edge_angle_inner > 0.0 || m->g.edge_angle_outer > 0.0;
}

void sl_raceway_pass_free(sl_raceway_pass_t *p)
{
    if (!p)
        return;
    for (size_t c = 0; p->cycle && c < p->n_cycles; c++)
        sl_trace_clear(&p->cycle[c].p_max);
    free(p->cycle);
    free(p->q1);
    free(p->q2);
    free(p->alpha1);
    free(p->alpha2);
    sl_flexible_rings_free(p->rings); /* the candidate's flexible rings (raceway_flexible.c) */
    if (p->acc)
        free(p->acc->cycle);
    free(p->acc);
    free(p);
}

int sl_raceway_pass_begin(const sl_dutycycle_t *dc, sl_sizing_t *s, sl_diag_t *diag)
{
    const sl_bearing_t *b = s->bearing;
    sl_raceway_pass_t *p = calloc(1, sizeof *p);
    if (!p)
        return sl_diag_set(diag, SL_ENOMEM, dc->path, 0, "sizing of bearing '%s': out of memory for the raceway",
                           b->name);
    s->raceway = p; /* owned by s from here (sl_sizing_clear) */
    sl_diag_t d;
    if (sl_raceway_model_init(&p->model, &b->raceway, &d) != SL_OK ||
        sl_raceway_model_rate(&p->model, s->ratings.ca, &d) != SL_OK) /* Qc from Ca: ISO/TS 16281 */
        return sl_diag_set(diag, SL_EINVAL, dc->path, 0, "bearing '%s': %.250s", b->name, d.message);
    p->n_elements = p->model.rows * p->model.g.balls;
    p->n_cycles = dc->n_cycles;
    size_t ne = (size_t)p->n_elements;
    p->cycle = calloc(dc->n_cycles ? dc->n_cycles : 1, sizeof *p->cycle);
    p->q1 = calloc(ne, sizeof *p->q1);
    p->q2 = calloc(ne, sizeof *p->q2);
    p->alpha1 = calloc(ne, sizeof *p->alpha1);
    p->alpha2 = calloc(ne, sizeof *p->alpha2);
    p->acc = calloc(1, sizeof *p->acc);
    if (p->acc && b->has_structure) { /* the flexible rings' candidates (raceway_flexible.c) */
        p->acc->collect = 1;
        p->acc->cycle = calloc(dc->n_cycles ? dc->n_cycles : 1, sizeof *p->acc->cycle);
    }
    if (!p->cycle || !p->q1 || !p->q2 || !p->alpha1 || !p->alpha2 || !p->acc || (p->acc->collect && !p->acc->cycle))
        return sl_diag_set(diag, SL_ENOMEM, dc->path, 0, "sizing of bearing '%s': out of memory for the raceway",
                           b->name);
    return SL_OK;
}

/* ---- the streaming pass ------------------------------------------------------------------ */

static int every_sample; /* sl_raceway_pass_set_every_sample */
static int study_cache = 1; /* sl_raceway_pass_set_study_cache */
static int study_screen = 1; /* sl_raceway_pass_set_study_screen */

static struct sl_raceway_held *held_new(size_t cap, int frames);
static void held_free(struct sl_raceway_held *h);
static struct sl_raceway_hold *hold_new(size_t cap);
static void hold_free(struct sl_raceway_hold *z);

void sl_raceway_pass_set_every_sample(int on)
{
    every_sample = on != 0;
}

void sl_raceway_pass_set_study_cache(int on)
{
    study_cache = on != 0;
}

/* a measured history of Fa, Fr, M (its M-angle from Fr): the load's direction in the machine not
 * measured (measured.c puts Fr along x) */
static int measured_without_lambda(const sl_dutycycle_t *dc, size_t c)
{
    const sl_measured_t *m = dc->measured ? &dc->measured[c] : NULL;
    if (!m || !m->present) return 0;
    for (size_t i = 0; i < m->n_columns; i++)
        if (m->column[i].kind == SL_MQ_LAMBDA) return 0;
    return 1;
}

int sl_raceway_stream_begin(sl_sizing_stream_t *a, size_t n_samples, sl_diag_t *diag)
{
    sl_raceway_pass_t *p = a->s->raceway;
    if (!p || !a->cs->in_duty)
        return SL_OK;
    sl_raceway_stream_t *r = calloc(1, sizeof *r);
    sl_raceway_cycle_t *cy = r ? &r->own : NULL; /* the piece's own figures (raceway_pass.h) */
    if (!r || sl_trace_init_buckets(&cy->p_max, 1, n_samples, a->s->acc->study ? SL_STUDY_TRACE_BUCKETS : 0) != SL_OK) {
        free(r);
        return sl_diag_set(diag, SL_ENOMEM, a->dc->path, 0, "sizing of bearing '%s' in cycle '%s': out of memory "
                           "for the raceway", a->s->bearing->name, a->cy->name);
    }
    r->p = p;
    r->factor = a->dc->duty.application_factor;
    r->with_life = !a->s->acc->study; /* information, in no check: a study leaves it out */
    r->cy = cy;
    r->dc = a->dc;
    r->c = a->c;
    r->k_first = a->k0;
    r->direction_known = !measured_without_lambda(a->dc, a->c);
    r->n_samples = n_samples;
    r->per_bucket = n_samples / SL_TRACE_BUCKETS + (n_samples % SL_TRACE_BUCKETS != 0); /* trace.h's grid */
    r->bucketed = !sl_raceway_pass_splits(n_samples);
    for (int i = 0; i < 8; i++)
        sl_xsum_zero(&r->damage_sum[i]);
    /* the rigid reach decides the truncation only without flexible rings (which solve it again) */
    r->want = !p->acc->collect && !r->bucketed ? a->s->acc->raceway_want : SL_SIZING_RACEWAY_ALL;
    a->raceway = r;
    /* a study's whole cycle, every sample solved, rigid rings, no life: held to its end (hold_end) */
    if (a->s->acc->study && !r->with_life && !r->bucketed && !p->acc->collect && a->k0 == 0 &&
        !(r->hold = hold_new(n_samples)))
        return sl_diag_set(diag, SL_ENOMEM, a->dc->path, 0, "sizing of bearing '%s' in cycle '%s': out of memory "
                           "for the raceway's held samples", a->s->bearing->name, a->cy->name);
    if (r->bucketed) { /* the bucket being filled and the room for the held-back ones */
        cy->bucket_samples = r->per_bucket;
        r->held = held_new(r->per_bucket, p->acc->collect);
        for (int i = 0; r->held && i < SL_RACEWAY_PASS_DEFERRED; i++)
            if ((r->spare[r->n_spare] = held_new(r->per_bucket, p->acc->collect)) != NULL)
                r->n_spare++;
        if (!r->held || r->n_spare < SL_RACEWAY_PASS_DEFERRED)
            return sl_diag_set(diag, SL_ENOMEM, a->dc->path, 0, "sizing of bearing '%s' in cycle '%s': out of "
                               "memory for the raceway's time buckets", a->s->bearing->name, a->cy->name);
    }
    return SL_OK;
}

int sl_raceway_pass_splits(size_t n_samples)
{
    size_t per_bucket = n_samples / SL_TRACE_BUCKETS + (n_samples % SL_TRACE_BUCKETS != 0); /* trace.h's grid */
    return every_sample || per_bucket <= SL_RACEWAY_PASS_EXACT_PER_BUCKET;
}

size_t sl_raceway_piece_grain(size_t n_samples)
{
    if (sl_raceway_pass_splits(n_samples))
        return 1;
    return n_samples / SL_TRACE_BUCKETS + (n_samples % SL_TRACE_BUCKETS != 0); /* trace.h's grid */
}

/* 1 / (life of each raceway in revolutions) at a displacement (sl_raceway_life: ISO/TS 16281's
 * equivalent element loads, L = (Qc/Qe)^3 in 10^6 revolutions) */
static void life_rate(const sl_raceway_model_t *m, const sl_raceway_displacement_t *d, double rate[8])
{
    sl_raceway_life_t life;
    sl_raceway_life(m, d, &life, NULL);
    for (int i = 0; i < 8; i++)
        rate[i] = isfinite(life.life[i]) && life.life[i] > 0.0 ? 1.0 / (life.life[i] * 1e6) : 0.0;
}

void sl_raceway_pass_ring_load(double fa, double fr, double m, const double lambda[5], sl_raceway_load_t *load)
{
    memset(load, 0, sizeof *load);
    load->fa = fa;
    load->fr = fr;
    load->m = m;
    double fr_l = hypot(lambda[0], lambda[1]), m_l = hypot(lambda[3], lambda[4]);
    if (!(fr_l > 0.0 && m_l > 0.0 && isfinite(fr_l * m_l)))
        return; /* no moment, or the direction not known: Fr along the pressed side */
    /* the side M presses down is (lambda5, -lambda4) / M (analysis/loadcase.c), 90 deg on from it
     * (counter-clockwise seen from above) (lambda4, lambda5) / M: the cosine and sine of Fr to it */
    double c = (lambda[0] * lambda[4] - lambda[1] * lambda[3]) / (fr_l * m_l);
    double s = (lambda[0] * lambda[3] + lambda[1] * lambda[4]) / (fr_l * m_l);
    load->fr = fr * c;
    load->fr_t = fr * s;
}

void sl_raceway_pass_load_frame(const double lambda[5], double q1, double frame[2])
{
    double fr_l = hypot(lambda[0], lambda[1]), m_l = hypot(lambda[3], lambda[4]);
    double side = m_l > 0.0 && isfinite(m_l) ? atan2(-lambda[3], lambda[4]) /* (lambda5, -lambda4): loadcase.c */
                  : fr_l > 0.0 && isfinite(fr_l) ? atan2(lambda[1], lambda[0]) : 0.5 * SL_PI;
    frame[1] = isfinite(q1) ? q1 : 0.0;
    /* from the boom's side: the upper carriage's +y (eta, its bodies' forward axis, README) */
    frame[0] = remainder(side - frame[1] - 0.5 * SL_PI, 2.0 * SL_PI);
}

sl_raceway_load_t sl_raceway_pass_factored(const sl_raceway_load_t *load, double factor)
{
    sl_raceway_load_t f = {factor * load->fa, factor * load->fr, factor * load->m, factor * load->fr_t,
                           factor * load->m_t};
    return f;
}

void sl_raceway_point_name(sl_raceway_point_t *pt, const sl_dutycycle_t *dc)
{
    const sl_cycle_t *cy = &dc->cycle[pt->cycle];
    snprintf(pt->source, sizeof pt->source, "cycle '%.63s' / %.63s, t = %.2f s", cy->name, cy->phase[pt->phase].name,
             pt->time);
}

/* the point of sample k, its name left out (point_at names it) */
static void point_fill(sl_raceway_point_t *pt, const sl_raceway_stream_t *r, size_t phase, double t,
                       const sl_raceway_load_t *load, size_t k, const sl_raceway_result_t *res)
{
    memset(pt, 0, sizeof *pt);
    pt->valid = 1;
    pt->at_sample = 1;
    pt->cycle = r->c;
    pt->phase = phase;
    pt->sample = k;
    pt->time = t;
    pt->fa = load->fa;
    pt->fr = load->fr;
    pt->fr_t = load->fr_t;
    pt->m = load->m;
    pt->direction = r->frame[0];
    pt->slew = r->frame[1];
    pt->factor = r->factor;
    pt->result = *res;
}

static void point_at(sl_raceway_point_t *pt, const sl_raceway_stream_t *r, size_t phase, double t,
                     const sl_raceway_load_t *load, size_t k, const sl_raceway_result_t *res)
{
    point_fill(pt, r, phase, t, load, k, res);
    sl_raceway_point_name(pt, r->dc);
}

/* ---- the candidates of the flexible rings (issue 27): the largest p_max of each phase and
 * sixteenth of the cycle (SL_RACEWAY_PASS_SEGMENTS: distinct load situations, a measured
 * history's single phase too), the SL_RACEWAY_PASS_CANDIDATES largest of them.  Exact in one pass:
 * an entry evicted was the smallest, and the list's smallest only grows, so a key that comes back
 * with a larger value has its own maximum. */
#define SL_RACEWAY_PASS_SEGMENTS 16

static size_t candidate_key(size_t phase, size_t k, size_t n_samples)
{
    return phase * SL_RACEWAY_PASS_SEGMENTS + (n_samples ? k * SL_RACEWAY_PASS_SEGMENTS / n_samples : 0);
}

/* the entry a sample of key with p_max (sample k) takes in list, or -1 (of equal values the
 * earlier sample) */
static int candidate_slot(const sl_raceway_point_t *list, int n, size_t n_samples, size_t key, double p_max, size_t k)
{
    int low = -1;
    for (int i = 0; i < n; i++) {
        if (candidate_key(list[i].phase, list[i].sample, n_samples) == key) {
            double v = list[i].result.p_max;
            return p_max > v || (p_max == v && k < list[i].sample) ? i : -1;
        }
        if (low < 0 || list[i].result.p_max < list[low].result.p_max) low = i;
    }
    if (n < SL_RACEWAY_PASS_CANDIDATES) return n;
    double v = list[low].result.p_max;
    return p_max > v || (p_max == v && k < list[low].sample) ? low : -1;
}

static void cycle_candidate(sl_raceway_stream_t *r, size_t phase, double t, const sl_raceway_load_t *load, size_t k,
                            const sl_raceway_result_t *res)
{
    sl_raceway_candidates_t *list = &r->candidates;
    if (!r->p->acc->collect) return;
    int i = candidate_slot(list->point, list->n, r->n_samples, candidate_key(phase, k, r->n_samples), res->p_max, k);
    if (i < 0) return;
    if (i == list->n) list->n++;
    point_fill(&list->point[i], r, phase, t, load, k, res);
}

/* one component of the start: the parabola (Lagrange) through the three samples before, at t */
static double extrapolate(const double *v, const double *tk, double t)
{
    double l0 = (t - tk[1]) * (t - tk[2]) / ((tk[0] - tk[1]) * (tk[0] - tk[2]));
    double l1 = (t - tk[0]) * (t - tk[2]) / ((tk[1] - tk[0]) * (tk[1] - tk[2]));
    double l2 = (t - tk[0]) * (t - tk[1]) / ((tk[2] - tk[0]) * (tk[2] - tk[1]));
    return l0 * v[0] + l1 * v[1] + l2 * v[2];
}

/* the start of a solve of sample k at time t: the parabola through the chain's last three solves
 * when they are the three samples before (the displacement moves smoothly with the loads), or
 * the last solve alone; 0: no start (the solver's own) */
static int chain_start(const sl_raceway_chain_t *c, size_t k, double t, sl_raceway_displacement_t *start)
{
    if (c->have == 0)
        return 0;
    *start = c->warm;
    const double tk[3] = {c->t_before2, c->t_before, c->t_warm};
    if (c->have < 3 || c->k_warm + 1 != k || !(tk[0] < tk[1] && tk[1] < tk[2] && tk[2] < t))
        return 1;
    const sl_raceway_displacement_t *d[3] = {&c->before2, &c->before, &c->warm};
    start->axial = extrapolate((double[3]){d[0]->axial, d[1]->axial, d[2]->axial}, tk, t);
    start->radial = extrapolate((double[3]){d[0]->radial, d[1]->radial, d[2]->radial}, tk, t);
    start->tilt = extrapolate((double[3]){d[0]->tilt, d[1]->tilt, d[2]->tilt}, tk, t);
    start->radial_t = extrapolate((double[3]){d[0]->radial_t, d[1]->radial_t, d[2]->radial_t}, tk, t);
    start->tilt_t = extrapolate((double[3]){d[0]->tilt_t, d[1]->tilt_t, d[2]->tilt_t}, tk, t);
    return 1;
}

/* sample k's solve joins the chain (a gap restarts the parabola's history) */
static void chain_push(sl_raceway_chain_t *c, size_t k, double t, const sl_raceway_displacement_t *d)
{
    if (c->have > 0 && c->k_warm + 1 != k)
        c->have = 0;
    c->before2 = c->before;
    c->t_before2 = c->t_before;
    c->before = c->warm;
    c->t_before = c->t_warm;
    c->warm = *d;
    c->t_warm = t;
    c->k_warm = k;
    if (c->have < 3)
        c->have++;
}

/* one solve of sample k along a chain; the edge scan left out where the sample can govern neither
 * the largest p_max nor the largest reach so far (p_floor, reach_floor: sl_raceway_solve_screened) */
static int chain_solve(const sl_raceway_model_t *m, sl_raceway_chain_t *c, const sl_raceway_load_t *load, size_t k,
                       double t, double p_floor, double reach_floor, sl_raceway_result_t *res, sl_diag_t *diag)
{
    sl_raceway_displacement_t start;
    int st = sl_raceway_solve_screened(m, load, chain_start(c, k, t, &start) ? &start : NULL, p_floor, reach_floor,
                                       res, diag);
    if (st == SL_OK)
        chain_push(c, k, t, &res->disp);
    return st;
}

/* the life rate at sample k's working load: from the factored solve when fs = 1, else its own
 * solve along the working-load chain; 0 when it fails (the static solve of the sample stood) */
static int working_rate(sl_raceway_stream_t *r, const sl_raceway_load_t *load, size_t k, double t,
                        const sl_raceway_result_t *factored, double rate[8])
{
    if (r->factor == 1.0) {
        life_rate(&r->p->model, &factored->disp, rate);
        return 1;
    }
    sl_raceway_displacement_t start, disp;
    sl_diag_t d;
    int have = chain_start(&r->life_chain, k, t, &start);
    if (sl_raceway_solve_displacement(&r->p->model, load, have ? &start : NULL, &disp, &d) != SL_OK)
        return 0;
    chain_push(&r->life_chain, k, t, &disp);
    life_rate(&r->p->model, &disp, rate);
    return 1;
}

/* the life of each raceway, Palmgren-Miner along the rolling: the mean of the damage rate at
 * both ends of a step times its revolutions |dq1| / 2 pi (as the sizing's rolling weighting);
 * at the working load (the life has no safety factor) */
static void add_life(sl_raceway_stream_t *r, const sl_ringload_sample_t *x, size_t k, const sl_raceway_load_t *load,
                     const sl_raceway_result_t *factored, const sl_raceway_result_t *factored_before)
{
    double q1 = x->q[0], dtheta = k > 0 ? fabs(q1 - r->prev_q1) : 0.0;
    r->prev_q1 = q1;
    double rate[8];
    if (dtheta > 0.0 && r->with_life) {
        if (!r->rate_valid && factored_before) { /* the step's first end: the sample before */
            if (r->factor == 1.0)
                life_rate(&r->p->model, &factored_before->disp, r->rate);
            else if (!working_rate(r, &r->load_before, k - 1, r->t_before_sample, NULL, r->rate))
                memset(r->rate, 0, sizeof r->rate);
        }
        if (!working_rate(r, load, k, x->info.t, factored, rate))
            memset(rate, 0, sizeof rate);
        for (int i = 0; i < 8; i++) /* a replay too: the sum runs from the cycle's first sample */
            r->damage[i] += 0.5 * (r->rate[i] + rate[i]) * dtheta / (2.0 * SL_PI);
        memcpy(r->rate, rate, sizeof rate);
        r->rate_valid = 1;
    } else {
        r->rate_valid = 0;
    }
    r->load_before = *load;
    r->t_before_sample = x->info.t;
}

/* ---- the loads of a bucketed cycle seen before (raceway_pass.h, SL_RACEWAY_PASS_KNOWN) ------- */

typedef struct {                         /* what a lookup and a dismissal read */
    double key[4];                       /* the working load, bit for bit: fa, fr, m, fr_t (m_t 0) */
    double p, reach;                     /* have_res: its solve's p_max and reach; else have_bound: the bound */
    unsigned char have_res, have_rate, have_bound;
    unsigned char reach_exact;           /* have_res and its edge scanned (reach not a bound) */
    unsigned after;                      /* 1 + the place of the load looked up after it last time (0: none) */
} known_load_t;

typedef struct {
    sl_raceway_result_t res;             /* have_res: its static solve at fs x load from the solver's own start */
    double rate[8];                      /* have_rate: its life rate (node_rate) */
} known_figures_t;

#define KNOWN_ROOM (3 * SL_RACEWAY_PASS_KNOWN / 4) /* the loads kept: the index at most 3/4 full */

/* a slot of the index: the load's place and its hash's top bits, so that a probe reads the index alone
 * and only a tag's match reads the load (a miss, as on a history that never repeats, touches no entry) */
typedef struct {
    unsigned short place;                /* 0 empty, else 1 + the load's place in e and f */
    unsigned short tag;                  /* the top 16 bits of the load's hash (known_hash) */
} known_slot_t;

_Static_assert(KNOWN_ROOM < 65536, "a known load's place + 1 fits known_slot_t.place");

struct sl_raceway_known {
    size_t n;                            /* loads kept, in the order first seen */
    unsigned last;                       /* 1 + the place of the last load looked up (0: none) */
    known_slot_t *index;                 /* SL_RACEWAY_PASS_KNOWN slots by hash, open addressing */
    double missed[4];                    /* the key last looked up and not found (a sample's load is looked up
                                            again as it is dismissed: known_below, then known_bounded) */
    size_t missed_n;                     /* 1 + n when it was: stale once a load is added (0: none) */
    size_t missed_at;                    /* the empty slot its probe ended at */
    unsigned short missed_tag;           /* and its tag */
    known_load_t *e;                     /* KNOWN_ROOM of them (a periodic history reads them in order) */
    known_figures_t *f;                  /* beside each */
};

static void known_free(struct sl_raceway_known *z)
{
    if (z) {
        free(z->index);
        free(z->e);
        free(z->f);
    }
    free(z);
}

static struct sl_raceway_known *known_new(void)
{
    struct sl_raceway_known *z = calloc(1, sizeof *z);
    if (z && (!(z->index = calloc(SL_RACEWAY_PASS_KNOWN, sizeof *z->index)) ||
              !(z->e = malloc(KNOWN_ROOM * sizeof *z->e)) || !(z->f = malloc(KNOWN_ROOM * sizeof *z->f)))) {
        known_free(z);
        return NULL;
    }
    return z;
}

/* the bits of a load mixed (each word times an odd constant, then splitmix64's finalizer, Steele, Lea
 * and Flood, OOPSLA 2014: the low bits of a float32's double are zero, so every bit is mixed down): its
 * low bits the load's first slot in the index, its top 16 bits the slot's tag */
static unsigned long long known_hash(const unsigned long long u[4])
{
    unsigned long long x = u[0] * 0x9E3779B97F4A7C15ULL ^ u[1] * 0xC2B2AE3D27D4EB4FULL ^
                           u[2] * 0x165667B19E3779F9ULL ^ u[3] * 0xD6E8FEB86659FD93ULL;
    x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ULL;
    x = (x ^ (x >> 27)) * 0x94D049BB133111EBULL;
    return x ^ (x >> 31);
}

/* the load at place slot - 1 looked up after the last one: remembered there as its follower */
static known_load_t *known_follows(struct sl_raceway_known *z, unsigned slot)
{
    if (z->last)
        z->e[z->last - 1].after = slot;
    z->last = slot;
    return &z->e[slot - 1];
}

/* a new entry of load key in the index's empty slot at (its hash's tag) */
static known_load_t *known_add(struct sl_raceway_known *z, size_t at, const double key[4], unsigned short tag)
{
    known_load_t *e = &z->e[z->n];
    memset(e, 0, sizeof *e);
    memcpy(e->key, key, 4 * sizeof *key);
    z->index[at] = (known_slot_t){(unsigned short)++z->n, tag};
    return known_follows(z, z->index[at].place);
}

/* the entry of a load, or (add) a new one while there is room; NULL: none (a load with a moment
 * across, which no sample has, is never kept).  The table is allocated on its first use */
static known_load_t *known_entry(sl_raceway_stream_t *r, const sl_raceway_load_t *f, int add)
{
    double key[4] = {f->fa, f->fr, f->m, f->fr_t}, zero = 0.0;
    if (!r->bucketed || memcmp(&f->m_t, &zero, sizeof zero) != 0 || (!r->known && !(r->known = known_new())))
        return NULL; /* no table: every load solved (the same bits, more time) */
    struct sl_raceway_known *z = r->known;
    unsigned after = z->last ? z->e[z->last - 1].after : 0;
    if (after && memcmp(z->e[after - 1].key, key, sizeof key) == 0) /* a history repeating itself */
        return &z->e[(z->last = after) - 1];
    if (z->missed_n == z->n + 1 && memcmp(z->missed, key, sizeof key) == 0) /* not found, and none added since */
        return add && z->n < KNOWN_ROOM ? known_add(z, z->missed_at, key, z->missed_tag) : NULL;
    unsigned long long u[4];
    memcpy(u, key, sizeof u);
    unsigned long long hash = known_hash(u);
    unsigned short tag = (unsigned short)(hash >> 48);
    size_t mask = SL_RACEWAY_PASS_KNOWN - 1;
    for (size_t i = 0, at = hash & mask; i < SL_RACEWAY_PASS_KNOWN; i++, at = (at + 1) & mask) {
        const known_slot_t *slot = &z->index[at]; /* linear probing */
        if (slot->place != 0 && slot->tag == tag && memcmp(z->e[slot->place - 1].key, key, sizeof key) == 0)
            return known_follows(z, slot->place);
        if (slot->place == 0) {
            if (add && z->n < KNOWN_ROOM)
                return known_add(z, at, key, tag);
            memcpy(z->missed, key, sizeof key);
            z->missed_n = z->n + 1;
            z->missed_at = at;
            z->missed_tag = tag;
            return NULL;
        }
    }
    return NULL;
}

/* the figures beside entry e of r's table */
static known_figures_t *known_figures(const sl_raceway_stream_t *r, const known_load_t *e)
{
    return &r->known->f[e - r->known->e];
}

/* the life rate at a node of the bucketed life: its working load solved from the solver's own
 * start (fs = 1 too: the node's factored solve may be screened out), so that the rate depends on
 * the node's load alone, whatever piece solves it (a load seen before: its rate kept); 0 when the
 * solve fails */
static void node_rate(sl_raceway_stream_t *r, const sl_raceway_load_t *load, double rate[8])
{
    known_load_t *e = known_entry(r, load, 1);
    if (e && e->have_rate) {
        memcpy(rate, known_figures(r, e)->rate, 8 * sizeof *rate);
        return;
    }
    sl_raceway_displacement_t disp;
    sl_diag_t d;
    if (sl_raceway_solve_displacement(&r->p->model, load, NULL, &disp, &d) != SL_OK)
        memset(rate, 0, 8 * sizeof *rate);
    else
        life_rate(&r->p->model, &disp, rate);
    if (e) {
        memcpy(known_figures(r, e)->rate, rate, 8 * sizeof *rate);
        e->have_rate = 1;
    }
}

/* the step into sample k (|dq1| = dtheta) joins the open bucket's rolling sums: R, and R_b its
 * share toward the bucket's end node b (bucket_life) */
static void bucket_step(sl_raceway_stream_t *r, size_t k, double dtheta)
{
    size_t last = r->n_samples - 1;
    size_t b = r->node_k + r->per_bucket < last ? r->node_k + r->per_bucket : last;
    r->roll += dtheta;
    r->roll_late += dtheta * (((double)(k - r->node_k) - 0.5) / (double)(b - r->node_k));
}

/* the node at sample k of working load `load`: the open bucket closed (its damage added, exactly,
 * where it rolls) and the next begun at k */
static void bucket_node(sl_raceway_stream_t *r, size_t k, const sl_raceway_load_t *load)
{
    if (k > 0 && r->roll > 0.0) { /* the bucket before k rolls: both nodes' rates */
        double rate[8];
        if (!r->node_rate_valid)
            node_rate(r, &r->node_load, r->node_rate);
        node_rate(r, load, rate);
        for (int i = 0; i < 8; i++) /* the trapezoid in the rolling angle, rate linear between the nodes */
            sl_xsum_add(&r->damage_sum[i],
                        (r->node_rate[i] * (r->roll - r->roll_late) + rate[i] * r->roll_late) / (2.0 * SL_PI));
        memcpy(r->node_rate, rate, sizeof rate);
        r->node_rate_valid = 1;
    } else {
        r->node_rate_valid = 0;
    }
    r->node_k = k;
    r->node_load = *load;
    r->roll = r->roll_late = 0.0;
}

/* The life of each raceway by time bucket (more than SL_RACEWAY_PASS_EXACT_PER_BUCKET samples
 * a bucket): the nodes are each bucket's first sample and the cycle's last; the damage rate is
 * taken linear in the sample index between a bucket's two nodes (a and b), so the per-sample
 * trapezoid sum_j (rate_(j-1) + rate_j)/2 |dq1_j| / 2 pi (add_life) becomes
 * [rate_a (R - R_b) + rate_b R_b] / 2 pi, R = sum_j |dq1_j| over the bucket's steps and R_b =
 * sum_j |dq1_j| (j - 1/2 - a)/(b - a) (the step's mid-point's share toward b).  A node's rate is
 * solved only where a bucket beside it rolls, from the solver's own start; the buckets' damage is
 * summed exactly (xsum.h).  A piece that begins at k0 > 0 (a node: pieces of a bucketed cycle
 * begin on the bucket grid) keeps its first sample's q1 and load (its head): the step into k0 and
 * the close of the bucket before are the join's (sl_raceway_stream_join), so that every piece
 * computes only its own samples and any split gives the one run's bits. */
static void bucket_life(sl_raceway_stream_t *r, const sl_ringload_sample_t *x, size_t k, const sl_raceway_load_t *load)
{
    double q1 = x->q[0];
    if (k > 0 && k == r->k_first) { /* the head: the bucket before is the piece before's */
        r->head = 1;
        r->head_q1 = q1;
        r->head_load = *load;
        r->prev_q1 = q1;
        r->node_k = k;
        r->node_load = *load;
        r->node_rate_valid = 0;
        r->roll = r->roll_late = 0.0;
        return;
    }
    double dtheta = k > 0 ? fabs(q1 - r->prev_q1) : 0.0;
    r->prev_q1 = q1;
    size_t last = r->n_samples - 1;
    if (k > 0 && k <= last)
        bucket_step(r, k, dtheta);
    if (k != 0 && k % r->per_bucket != 0 && k != last)
        return; /* inside a bucket */
    bucket_node(r, k, load);
}

/* ---- the static checks by bucket ----------------------------------------------------------- */

/* where a held sample is (its working load: the bucket's load[]) */
typedef struct {
    double t;
    size_t phase;
    size_t k;                            /* its sample (the bucket's held samples thin out: held_cells) */
} held_sample_t;

/* a solved sample's bound, kept across the levels of a bisection: the metric at its solve */
typedef struct {
    sl_raceway_metric_t *k;              /* NULL: no metric there (no bound: bisect) */
} held_near_t;

struct sl_raceway_held {
    size_t k0, n, cap;                   /* the bucket's first sample, its samples held, room */
    held_sample_t *s;
    sl_raceway_load_t *load;             /* each sample's working load (m_t 0) */
    double (*frame)[2];                  /* with a structure: each sample's load frame (sl_raceway_pass_load_frame) */
    size_t rep;                          /* the solved representative (index into s) */
    sl_raceway_displacement_t rep_disp;
    double rep_force_error;              /* its solve's residual force, N (Euclidean bound) */
    held_near_t rep_near;                /* its bound over the bucket */
    double priority;                     /* the bound of p_max over the bucket (HUGE_VAL: none found) */
};

static struct sl_raceway_held *held_new(size_t cap, int frames)
{
    struct sl_raceway_held *h = calloc(1, sizeof *h);
    if (h && (!(h->s = malloc(cap * sizeof *h->s)) || !(h->load = malloc(cap * sizeof *h->load)) ||
              (frames && !(h->frame = malloc(cap * sizeof *h->frame))))) {
        free(h->s);
        free(h->load);
        free(h);
        return NULL;
    }
    if (h)
        h->cap = cap;
    return h;
}

static void held_free(struct sl_raceway_held *h)
{
    if (h) {
        free(h->s);
        free(h->load);
        free(h->frame);
        sl_raceway_metric_free(h->rep_near.k);
    }
    free(h);
}

static sl_raceway_load_t held_factored(const sl_raceway_stream_t *r, const struct sl_raceway_held *h, size_t i)
{
    return sl_raceway_pass_factored(&h->load[i], r->factor);
}

/* the solver's load scale (raceway.c solve's fscale): the largest generalized force, or the
 * preload's force on every ball */
/* the larger of a and b, NaN only when both are (fmax's, inline: load_scale runs on every held sample) */
static double max2(double a, double b)
{
    return a > b || b != b ? a : b;
}

static double load_scale(const sl_raceway_model_t *m, const sl_raceway_load_t *f)
{
    double rr = 0.5 * m->g.pitch_diameter, nb = (double)(m->rows * m->g.balls);
    double s = max2(max2(fabs(f->fa), fabs(f->fr)), max2(fabs(f->m / rr), max2(fabs(f->fr_t), fabs(f->m_t / rr))));
    return max2(s, m->play < 0.0 ? nb * m->k_pair * pow(-m->play, 1.5) : 0.0); /* Q = K delta^1.5, Hertz */
}

/* a solved sample against the cycle's largest p_max and reach; of equal values the earlier sample
 * (the per-sample pass keeps the first; here the samples come out of time order).  Every solved
 * sample's figures depend on its load alone (held_solve), a sample left unsolved is bounded below
 * the maxima so far or known below them (or equal at a later sample: known_below), so the maxima
 * are the cycle's own whatever the order and the split. */
static void consider_sample(sl_raceway_stream_t *r, const struct sl_raceway_held *h, size_t i,
                            const sl_raceway_result_t *res)
{
    sl_raceway_cycle_t *cy = r->cy;
    const held_sample_t *x = &h->s[i];
    const sl_raceway_load_t load = h->load[i];
    size_t k = x->k;
    if (h->frame) /* the points below take it */
        r->frame[0] = h->frame[i][0], r->frame[1] = h->frame[i][1];
    const sl_raceway_point_t *g = &cy->governing, *t = &cy->truncation;
    if (!g->valid || res->p_max > g->result.p_max || (res->p_max == g->result.p_max && k < g->sample))
        point_at(&cy->governing, r, x->phase, x->t, &load, k, res);
    if (has_edge(&r->p->model) &&
        (!t->valid || res->reach > t->result.reach || (res->reach == t->result.reach && k < t->sample)))
        point_at(&cy->truncation, r, x->phase, x->t, &load, k, res);
}

/* the static solve of held sample i from the solver's own start (so that its figures are its load's
 * alone: a load solved before in the stream is not solved again), considered; its residual force in
 * *error; screen 0: the edge scan made whatever the maxima (the representative's).  The scan is left
 * out only below the largest p_max so far (not at it: a sample equal to it may govern, the earlier
 * of equal ones), so a load's figures kept with their scan are those of a screened solve wherever
 * either can change a maximum, and kept without it (the floors only rise) those of any later one */
static int held_solve(sl_raceway_stream_t *r, const struct sl_raceway_held *h, size_t i, int screen,
                      sl_raceway_result_t *res, double *error)
{
    sl_raceway_cycle_t *cy = r->cy;
    const sl_raceway_model_t *m = &r->p->model;
    sl_raceway_load_t f = held_factored(r, h, i);
    known_load_t *e = known_entry(r, &h->load[i], 1);
    if (e && e->have_res && (screen || e->reach_exact)) {
        *res = known_figures(r, e)->res;
    } else {
        double p_floor = screen && cy->governing.valid ? nextafter(cy->governing.result.p_max, -HUGE_VAL) : -HUGE_VAL;
        double reach_floor = screen && cy->truncation.valid ? cy->truncation.result.reach : -HUGE_VAL;
        sl_diag_t d;
        int st = sl_raceway_solve_screened(m, &f, NULL, p_floor, reach_floor, res, &d);
        if (st != SL_OK) {
            r->status = SL_ECHECK;
            snprintf(r->message, sizeof r->message, "the raceway distribution at %.3g x the load at t = %.3f s (phase "
                     "'%.63s'): %.200s", r->factor, h->s[i].t, r->dc->cycle[r->c].phase[h->s[i].phase].name, d.message);
            return st;
        }
        cy->solved++;
        if (res->iterations > cy->max_iterations)
            cy->max_iterations = res->iterations;
        if (e) {
            known_figures(r, e)->res = *res;
            e->p = res->p_max;
            e->reach = res->reach;
            e->reach_exact = (unsigned char)!res->reach_is_bound;
            e->have_res = 1;
        }
    }
    *error = sqrt(5.0) * res->residual * load_scale(m, &f); /* |residual| <= sqrt(5) x its largest component */
    consider_sample(r, h, i, res);
    return SL_OK;
}

/* the bound of p_max and reach over held samples [lo, hi) from the solve of sample s there, nr
 * its metric (sl_raceway_metric_bound_spread): the spread of the loads against s's in the stiffness's
 * metric (sl_raceway_load_spread of the working loads, times fs), widened by both solves' residual
 * forces (s's own and at most 1e-9 of the load scale for the others: raceway.c's convergence) and
 * by the rounding of fs x load (1e-15 of the scale); 0 when no bound is found */
static int range_bound(const sl_raceway_stream_t *r, const struct sl_raceway_held *h, size_t lo, size_t hi, size_t s,
                       const held_near_t *nr, double s_error, sl_raceway_near_t *b)
{
    if (!nr->k)
        return 0;
    const sl_raceway_model_t *m = &r->p->model;
    double rr = 0.5 * m->g.pitch_diameter, scale = 0.0;
    for (size_t i = lo; i < hi; i++) { /* load_scale's largest force, at the working load */
        const sl_raceway_load_t *f = &h->load[i];
        scale = max2(scale, max2(max2(fabs(f->fa), fabs(f->fr)), max2(fabs(f->m / rr), fabs(f->fr_t))));
    }
    double nb = (double)(m->rows * m->g.balls);
    scale = max2(r->factor * scale * (1.0 + 1e-15), m->play < 0.0 ? nb * m->k_pair * pow(-m->play, 1.5) : 0.0); /* load_scale's */
    sl_raceway_spread_t sp;
    sl_raceway_load_spread(nr->k, h->load + lo, hi - lo, &h->load[s], &sp);
    double c = r->factor * (1.0 + 1e-15); /* fs x the working loads' spread (fs > 0) */
    sp.dk *= c;
    sp.lo *= c;
    sp.hi *= c;
    sp.across *= c;
    return sl_raceway_metric_bound_spread(nr->k, &sp, s_error + sqrt(5.0) * (1e-9 + 1e-15) * scale, b);
}

/* the bound below the largest p_max and reach solved so far: no sample of the range can govern */
static int below_maxima(const sl_raceway_stream_t *r, const sl_raceway_near_t *b)
{
    const sl_raceway_cycle_t *cy = r->cy;
    if (!(cy->governing.valid && b->p_max < cy->governing.result.p_max))
        return 0;
    return !has_edge(&r->p->model) || (cy->truncation.valid && b->reach < cy->truncation.result.reach);
}

/* held sample i's load is known and can change no maximum: its solve's figures (the sample's own: a
 * function of its load) below the maxima, or equal to one at a later sample (of equal values the
 * earlier governs; not with the flexible rings' candidates), or its bound below them */
static int known_below(sl_raceway_stream_t *r, const struct sl_raceway_held *h, size_t i)
{
    const sl_raceway_cycle_t *cy = r->cy;
    known_load_t *e = cy->governing.valid && r->known ? known_entry(r, &h->load[i], 0) : NULL;
    if (!e || !(e->have_res || e->have_bound))
        return 0;
    size_t k = h->s[i].k;
    int ties = !r->p->acc->collect, p_exact = e->have_res, reach_exact = e->reach_exact;
    double p = e->p, reach = e->reach;
    const sl_raceway_point_t *g = &cy->governing, *t = &cy->truncation;
    int p_ok = p < g->result.p_max || (ties && p_exact && p == g->result.p_max && k > g->sample);
    if (!p_ok || !has_edge(&r->p->model))
        return p_ok;
    return t->valid && (reach < t->result.reach || (ties && reach_exact && reach == t->result.reach && k > t->sample));
}

/* every held sample of [lo, hi) known below the maxima */
static int known_range(sl_raceway_stream_t *r, const struct sl_raceway_held *h, size_t lo, size_t hi)
{
    for (size_t i = lo; i < hi; i++)
        if (!known_below(r, h, i))
            return 0;
    return 1;
}

/* the loads of held samples [lo, hi), a range dismissed below the maxima by its bound b, keep b (the
 * tighter of two); none once the table is 3/4 full */
static void known_bounded(sl_raceway_stream_t *r, const struct sl_raceway_held *h, size_t lo, size_t hi,
                          const sl_raceway_near_t *b)
{
    double reach = has_edge(&r->p->model) ? b->reach : 0.0;
    for (size_t i = lo; i < hi; i++) {
        known_load_t *e = known_entry(r, &h->load[i], 1);
        if (!e)
            return;
        if (e->have_res) /* its own figures, exact */
            continue;
        if (!e->have_bound || b->p_max < e->p)
            e->p = b->p_max;
        if (!e->have_bound || reach < e->reach)
            e->reach = reach;
        e->have_bound = 1;
    }
}

/* ---- cells of load space (raceway_pass.h SL_RACEWAY_PASS_CELLS) ---------------------------- */

/* what a lookup reads, one cache line a cell (aligned to it: cells_new); its centre beside it (the table's) */
typedef struct {
    _Alignas(64) int key[5];             /* level + 1 (0: an empty slot), the indices in Fa, Fr, M, Fr across */
    unsigned uses;                       /* its lookups since made, on top of the table's base when made */
    unsigned char found;                 /* 1: p_max and reach bound the cell's at fs x load */
    unsigned char solved;                /* 1: its centre holds the displacement solved at its centre */
    double p_max, reach;                 /* the bound's (sl_raceway_near_t's; its q_max and radius not kept) */
} cell_t;

_Static_assert(sizeof(cell_t) == 64, "a cell is one cache line");

#define CELL_ZERO INT_MIN                /* the index of a zero Fr across: that side is the one value 0 */
#define CELL_INDEX_MAX 1048576.0         /* |load / side| below 2^20: the index's rounding under 1e-9 of a side */
#define CELL_WIDEN 1e-6                  /* of a side, each way: the box holds every load whose index is its */
#define CELL_CREDIT 512                  /* cells_repaid: CELL_CREDIT / CELL_REPAY cells before the first dismissal */
#define CELL_REPAY 2                     /* cells_repaid: the samples dismissed that each further cell needs */

static size_t cell_slots_set;            /* sl_raceway_pass_set_cell_slots (0: SL_RACEWAY_PASS_CELLS) */

void sl_raceway_pass_set_cell_slots(size_t slots)
{
    cell_slots_set = slots;
}

struct sl_raceway_cells {
    size_t size;                                 /* slots, a power of two */
    size_t window;                               /* a cell's slots: the window from its hash, at most size */
    double side[SL_RACEWAY_PASS_CELL_LEVELS][4]; /* each level's: dFa, dFr, dM, dFr across (raceway_pass.h) */
    double inv[SL_RACEWAY_PASS_CELL_LEVELS][4];  /* their inverses */
    cell_t *last[SL_RACEWAY_PASS_CELL_LEVELS];   /* each level's cell looked up last (NULL: none): a history
                                                    stays in a cell for some samples */
    int hint;                                    /* the level of the last sample's dismissal (-1: none) */
    size_t made, dismissed;                      /* the cells bounded, the samples they dismissed (cells_repaid) */
    unsigned base;                               /* the uses of the last cell replaced: a new cell's start */
    cell_t *slot;                                /* size of them, aligned to a cache line */
    void *slot_block;                            /* the allocation they lie in (calloc's: a large one's zero
                                                    pages are only touched as cells are made) */
    sl_raceway_displacement_t *centre;           /* beside each slot: the start of its smaller cells' centre
                                                    solves (read only as one is made, so not in its line) */
    unsigned *tag;                               /* beside each slot: 0 empty, else its cell's key's tag
                                                    (cell_tag), so that a probe reads one cache line of
                                                    tags and only a match reads the cell */
};

static void cells_free(struct sl_raceway_cells *z)
{
    if (z) {
        free(z->slot_block);
        free(z->centre);
        free(z->tag);
    }
    free(z);
}

/* the table's slots: sl_raceway_pass_set_cell_slots's (a power of two, at least 1) or SL_RACEWAY_PASS_CELLS */
static size_t cells_size(void)
{
    size_t n = 1;
    while (n < cell_slots_set && n < SL_RACEWAY_PASS_CELLS)
        n *= 2;
    return cell_slots_set ? n : SL_RACEWAY_PASS_CELLS;
}

/* the grid at the bearing's load scale (raceway_pass.h): F0 = Z Qlim sin a0, Qlim = (p_lim / p_coef)^3 (p0 =
 * p_coef Q^(1/3), Hertz); dFa = F0 / L, dFr = dFa tan(a0) / 2 and dM = dFa Dpw / 4 (DG03's Qmax: 2 Fr / (Z cos a),
 * Fa / (Z sin a), 4 M / (Dpw Z sin a) in equal steps); NULL: no memory, or no scale (no cells: the buckets' screens) */
static struct sl_raceway_cells *cells_new(const sl_raceway_model_t *m)
{
    double p_coef = max2(m->inner.p_coef, m->outer.p_coef), a0 = m->g.contact_angle;
    double q_lim = pow(m->p_limit / p_coef, 3.0), nb = (double)(m->rows * m->g.balls);
    double d_fa = nb * q_lim * sin(a0) / SL_RACEWAY_PASS_CELL_DIVISIONS;
    if (!(d_fa > 0.0) || !isfinite(d_fa))
        return NULL;
    struct sl_raceway_cells *z = calloc(1, sizeof *z);
    if (z) {
        z->size = cells_size();
        z->window = z->size < SL_RACEWAY_PASS_CELL_WINDOW ? z->size : SL_RACEWAY_PASS_CELL_WINDOW;
        z->hint = -1;
    }
    if (z && (!(z->slot_block = calloc(z->size + 1, sizeof *z->slot)) ||
              !(z->centre = calloc(z->size, sizeof *z->centre)) || !(z->tag = calloc(z->size, sizeof *z->tag)))) {
        cells_free(z);
        return NULL;
    }
    if (z) /* the first cache line in the block */
        z->slot = (cell_t *)((char *)z->slot_block + (64 - (uintptr_t)z->slot_block % 64) % 64);
    for (int l = 0; z && l < SL_RACEWAY_PASS_CELL_LEVELS; l++) { /* each level's sides half the last's */
        double d = ldexp(d_fa, -l), side[4] = {d, d * tan(a0) / 2.0, d * m->g.pitch_diameter / 4.0, d * tan(a0) / 2.0};
        for (int c = 0; c < 4; c++) {
            z->side[l][c] = side[c];
            z->inv[l][c] = 1.0 / side[c];
        }
    }
    return z;
}

/* the index of value v on a side whose inverse length is inv (0: out of the grid's range) */
static int cell_index(double v, double inv, int *i)
{
    double q = floor(v * inv);
    if (!(fabs(q) < CELL_INDEX_MAX))
        return 0;
    *i = (int)q;
    return 1;
}

/* a key's bits mixed: its low bits the first slot of its window (size - 1: the mask of a power of two) */
static unsigned long long cell_hash(const int key[5])
{
    unsigned long long x = 0;
    for (int c = 0; c < 5; c++) /* each index times an odd constant, then splitmix64's finalizer (known_hash's) */
        x = (x ^ (unsigned long long)(unsigned)key[c]) * 0x9E3779B97F4A7C15ULL;
    x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ULL;
    x = (x ^ (x >> 27)) * 0x94D049BB133111EBULL;
    return x ^ (x >> 31);
}

/* a key's tag: its hash's top 32 bits, never 0 (an empty slot's) */
static unsigned cell_tag(unsigned long long hash)
{
    return (unsigned)(hash >> 32) | 1u;
}

/* the box of a cell's working loads, widened by CELL_WIDEN of a side each way, times fs (fs > 0: the
 * rounding of fs x load is monotone, so fs x any load of the cell lies in fs x the box) */
static void cell_box(const sl_raceway_stream_t *r, const double side[4], const int key[5], sl_raceway_load_t *lo,
                     sl_raceway_load_t *hi)
{
    double l[4], h[4];
    for (int c = 0; c < 4; c++) {
        if (key[c + 1] == CELL_ZERO) {
            l[c] = h[c] = 0.0;
            continue;
        }
        l[c] = ((double)key[c + 1] - CELL_WIDEN) * side[c];
        h[c] = ((double)key[c + 1] + 1.0 + CELL_WIDEN) * side[c];
    }
    sl_raceway_load_t a = {l[0], l[1], l[2], l[3], 0.0}, b = {h[0], h[1], h[2], h[3], 0.0};
    *lo = sl_raceway_pass_factored(&a, r->factor);
    *hi = sl_raceway_pass_factored(&b, r->factor);
}

/* the slot a new cell takes in the window from slot `at`: an empty one, else the least used (the first of
 * equals), whose uses become the table's base (raceway_pass.h: LFU with dynamic aging) */
static cell_t *cell_victim(struct sl_raceway_cells *z, size_t at)
{
    cell_t *v = NULL;
    for (size_t n = 0; n < z->window; n++) {
        cell_t *e = &z->slot[(at + n) & (z->size - 1)];
        if (e->key[0] == 0)
            return e;
        if (!v || e->uses < v->uses)
            v = e;
    }
    z->base = v->uses;
    return v;
}

/* a new cell only while the samples the cells dismissed pay for them: CELL_REPAY dismissals a cell,
 * CELL_CREDIT aside.  A cell costs a solve and a metric (sl_raceway_box_bound) and a dismissal saves
 * the buckets' screens of one sample (at most a solve, much less on a smooth load), so a stream whose
 * cells are seldom used again stops making them (measured on --piece=41/64 of the working cycle at step
 * 0.0002, 1408 samples: 3700-5800 cells by candidate against 570-750 samples dismissed, 0.95 s CPU, 0.05 s
 * without cells; test_merge.sh bucketed), and its samples go to the screens.  A cell only dismisses a
 * sample below the maxima so far: which cells are made changes no figure (raceway_pass.h) */
static int cells_repaid(const struct sl_raceway_cells *z)
{
    return z->made * CELL_REPAY < z->dismissed + CELL_CREDIT;
}

/* the cell of working load f at a level (its sides halved `level` times), found or (make) made with its
 * bound, in an empty slot of its window or in place of the window's least used cell; its centre solved
 * from the centre of the cell of the level above it (the one looked up last there: the walk of
 * cell_dismissed goes down from level 0); without make only one made before; NULL: none */
static cell_t *cell_entry(sl_raceway_stream_t *r, const sl_raceway_load_t *f, int level, int make)
{
    struct sl_raceway_cells *z = r->cells;
    double v[4] = {f->fa, f->fr, f->m, f->fr_t};
    int key[5] = {level + 1, 0, 0, 0, 0};
    for (int c = 0; c < 4; c++) {
        if (c == 3 && f->fr_t == 0.0)
            key[4] = CELL_ZERO;
        else if (!cell_index(v[c], z->inv[level][c], &key[c + 1]))
            return NULL;
    }
    cell_t *e = z->last[level];
    if (e && memcmp(e->key, key, sizeof key) == 0) {
        e->uses += e->uses < UINT_MAX;
        return e;
    }
    unsigned long long hash = cell_hash(key);
    unsigned tag = cell_tag(hash);
    size_t at = hash & (z->size - 1);
    for (size_t n = 0; n < z->window; n++) { /* a slot once taken stays taken: a cell lies before the first empty */
        size_t i = (at + n) & (z->size - 1);
        if (z->tag[i] == 0)
            break;
        e = &z->slot[i];
        if (z->tag[i] == tag && memcmp(e->key, key, sizeof key) == 0) {
            e->uses += e->uses < UINT_MAX;
            return z->last[level] = e;
        }
    }
    if (!make)
        return NULL;
    if (!cells_repaid(z)) /* a new cell would not pay for itself: the buckets' screens take the sample */
        return NULL;
    const cell_t *up = level > 0 ? z->last[level - 1] : NULL;
    sl_raceway_displacement_t start = up && up->solved ? z->centre[up - z->slot] : (sl_raceway_displacement_t){0};
    int warm = up && up->solved; /* copied: the new cell may take the slot of the one above */
    sl_raceway_load_t lo, hi;
    sl_raceway_near_t b;
    int solved = 0;
    cell_box(r, z->side[level], key, &lo, &hi);
    e = cell_victim(z, at); /* a z->last[] on it: its key is the new cell's, compared before use */
    memcpy(e->key, key, sizeof key);
    z->tag[e - z->slot] = tag;
    e->found = (unsigned char)(sl_raceway_box_bound(&r->p->model, &lo, &hi, warm ? &start : NULL,
                                                    &z->centre[e - z->slot], &solved, &b) != 0);
    e->solved = (unsigned char)(solved != 0);
    e->p_max = b.p_max;
    e->reach = b.reach;
    e->uses = z->base + (z->base < UINT_MAX);
    z->made++;
    r->cy->cells++;
    return z->last[level] = e;
}

/* the cell's bound below the maxima so far (below_maxima of its p_max and reach) */
static int cell_below(const sl_raceway_stream_t *r, const cell_t *e)
{
    sl_raceway_near_t b = {0.0, 0.0, e->p_max, e->reach};
    return e->found && below_maxima(r, &b);
}

/* 1 when working load f lies in a cell whose bound is below the maxima so far (below_maxima), that
 * bound into *b: the coarsest cell first, then the cells of half its side, to SL_RACEWAY_PASS_CELL_LEVELS */
static int cell_dismissed(sl_raceway_stream_t *r, const sl_raceway_load_t *f, sl_raceway_near_t *b)
{
    if (!r->cy->governing.valid || (!r->cells && !(r->cells = cells_new(&r->p->model))))
        return 0;
    struct sl_raceway_cells *z = r->cells;
    const cell_t *e = z->hint >= 0 ? cell_entry(r, f, z->hint, 0) : NULL; /* the last dismissal's level first */
    int level = z->hint;
    if (!e || !cell_below(r, e))
        for (level = 0; level < SL_RACEWAY_PASS_CELL_LEVELS; level++) {
            if (!(e = cell_entry(r, f, level, 1)))
                return 0;
            if (cell_below(r, e))
                break;
        }
    if (level >= SL_RACEWAY_PASS_CELL_LEVELS)
        return 0;
    z->hint = level;
    z->dismissed++;
    *b = (sl_raceway_near_t){0.0, 0.0, e->p_max, e->reach};
    return 1;
}

/* the held samples of h (its representative aside) in a cell below the maxima so far left out, the others
 * kept in their order: what the buckets' screens then take */
static void held_cells(sl_raceway_stream_t *r, struct sl_raceway_held *h)
{
    size_t kept = 0, rep = h->rep;
    sl_raceway_near_t b;
    for (size_t i = 0; i < h->n; i++) {
        if (i != rep && known_below(r, h, i)) /* seen before (a repeating history): a hash, not a cell */
            continue;
        if (i != rep && cell_dismissed(r, &h->load[i], &b)) {
            r->cy->cell_dismissed++;
            known_bounded(r, h, i, i + 1, &b); /* its load known below the cell's bound: the next time a hash */
            continue;
        }
        if (i == rep)
            h->rep = kept;
        h->s[kept] = h->s[i];
        h->load[kept] = h->load[i];
        if (h->frame)
            h->frame[kept][0] = h->frame[i][0], h->frame[kept][1] = h->frame[i][1];
        kept++;
    }
    h->n = kept;
}

/* one half of a bisected range: its solved sample, that solve's bound over the half, and the bound */
typedef struct {
    size_t lo, hi, s;
    sl_raceway_displacement_t disp;
    double error;
    held_near_t own;                     /* the half's own (its middle solved), or unused (s the parent's) */
    const held_near_t *nr;
    int found;
    sl_raceway_near_t b;
} held_half_t;

static int held_range_known(sl_raceway_stream_t *r, const struct sl_raceway_held *h, held_half_t *x);

/* a held sample left to solve after the per-sample screen: its bound (found 0: none) */
typedef struct {
    size_t i;
    int found;
    sl_raceway_near_t b;
} held_pending_t;

/* the larger bound first (none found: first of all), of equal ones the earlier sample */
static int by_bound(const void *x, const void *y)
{
    const held_pending_t *u = x, *v = y;
    double pu = u->found ? u->b.p_max : HUGE_VAL, pv = v->found ? v->b.p_max : HUGE_VAL;
    return pu > pv ? -1 : pu < pv ? 1 : (u->i > v->i) - (u->i < v->i);
}

/* a range of at most SL_RACEWAY_PASS_PER_SAMPLE held samples, sample s of them solved (its metric
 * nr): each other sample bounded alone from s (range_bound over that sample: its own direction, the
 * tightest of the metric's bounds) and dismissed below the maxima so far; those bounded above them
 * solved in decreasing bound, each bound tested again against the maxima as they rise; those s
 * bounds not (too far from it for the metric's radius) taken in time order, each bounded from the
 * last of them solved (a step or a few away) or else solved from the solver's own start and its
 * metric made for the next.  No solve of a middle, no bisection: on a noisy load a range's spread
 * bounds nothing (raceway_pass.h) */
static int held_samples(sl_raceway_stream_t *r, const struct sl_raceway_held *h, const held_half_t *x)
{
    held_pending_t pend[SL_RACEWAY_PASS_PER_SAMPLE];
    size_t n = 0, n_far = 0, far[SL_RACEWAY_PASS_PER_SAMPLE];
    for (size_t i = x->lo; i < x->hi; i++) {
        if (i == x->s || known_below(r, h, i))
            continue;
        held_pending_t *q = &pend[n];
        q->i = i;
        q->found = range_bound(r, h, i, i + 1, x->s, x->nr, x->error, &q->b);
        if (q->found && below_maxima(r, &q->b)) /* dismissed: below the maxima so far */
            known_bounded(r, h, i, i + 1, &q->b);
        else if (q->found)
            n++;
        else
            far[n_far++] = i;
    }
    qsort(pend, n, sizeof *pend, by_bound);
    sl_raceway_result_t res;
    double error;
    for (size_t j = 0; j < n; j++) {
        const held_pending_t *q = &pend[j];
        if (q->found && below_maxima(r, &q->b)) { /* the maxima rose past its bound */
            known_bounded(r, h, q->i, q->i + 1, &q->b);
            continue;
        }
        if (!known_below(r, h, q->i) && held_solve(r, h, q->i, 1, &res, &error) != SL_OK)
            return r->status;
    }
    held_near_t near = {NULL};
    size_t s_near = 0;
    double e_near = 0.0;
    int st = SL_OK;
    for (size_t j = 0; j < n_far && st == SL_OK; j++) {
        size_t i = far[j];
        sl_raceway_near_t b;
        if (known_below(r, h, i))
            continue;
        if (near.k && range_bound(r, h, i, i + 1, s_near, &near, e_near, &b) && below_maxima(r, &b)) {
            known_bounded(r, h, i, i + 1, &b);
            continue;
        }
        if ((st = held_solve(r, h, i, 1, &res, &error)) != SL_OK)
            break;
        sl_raceway_metric_free(near.k);
        near.k = j + 1 < n_far ? sl_raceway_metric_new(&r->p->model, &res.disp) : NULL; /* NULL: none, solve on */
        s_near = i;
        e_near = error;
    }
    sl_raceway_metric_free(near.k);
    return st;
}

/* held samples [lo, hi), sample s of them solved (its bound nr): bounded from s, or bisected (each
 * half bounded from s or from its own middle, solved from the solver's own start) down to single
 * samples */
static int held_range(sl_raceway_stream_t *r, const struct sl_raceway_held *h, size_t lo, size_t hi, size_t s,
                      const sl_raceway_displacement_t *disp, const held_near_t *nr, double s_error)
{
    held_half_t x = {.lo = lo, .hi = hi, .s = s, .disp = *disp, .error = s_error, .nr = nr};
    if (hi - lo <= 1)
        return SL_OK;
    x.found = range_bound(r, h, lo, hi, s, nr, s_error, &x.b);
    return held_range_known(r, h, &x);
}

/* a range whose bound is known: dismissed below the maxima so far, or both halves' middles solved
 * first and the halves taken in decreasing bound (the one likelier to hold the maximum first: it
 * raises the maxima the other is bounded against, as on a rising load) */
static int held_range_known(sl_raceway_stream_t *r, const struct sl_raceway_held *h, held_half_t *x)
{
    if (x->hi - x->lo <= 1)
        return SL_OK;
    if (x->found && below_maxima(r, &x->b)) {
        known_bounded(r, h, x->lo, x->hi, &x->b);
        return SL_OK;
    }
    if (known_range(r, h, x->lo, x->hi)) /* every load seen before, below the maxima */
        return SL_OK;
    if (x->hi - x->lo <= SL_RACEWAY_PASS_PER_SAMPLE && x->nr && x->nr->k && x->s >= x->lo && x->s < x->hi)
        return held_samples(r, h, x);
    size_t mid = x->lo + (x->hi - x->lo) / 2;
    held_half_t half[2] = {{.lo = x->lo, .hi = mid}, {.lo = mid, .hi = x->hi}};
    int st = SL_OK;
    for (int i = 0; i < 2 && st == SL_OK; i++) {
        held_half_t *y = &half[i];
        if (known_range(r, h, y->lo, y->hi)) { /* no solve: every load seen before, below the maxima */
            y->hi = y->lo;
            continue;
        }
        if (x->s >= y->lo && x->s < y->hi) { /* bounded from the parent's solve */
            y->s = x->s;
            y->disp = x->disp;
            y->error = x->error;
            y->nr = x->nr;
        } else {
            sl_raceway_result_t res;
            y->s = y->lo + (y->hi - y->lo) / 2;
            if ((st = held_solve(r, h, y->s, 1, &res, &y->error)) != SL_OK)
                break;
            y->disp = res.disp;
            if (y->hi - y->lo > 1)
                y->own.k = sl_raceway_metric_new(&r->p->model, &y->disp); /* NULL: no bound, bisected down */
            y->nr = &y->own;
        }
        if (y->hi - y->lo > 1)
            y->found = range_bound(r, h, y->lo, y->hi, y->s, y->nr, y->error, &y->b);
    }
    double p0 = half[0].found ? half[0].b.p_max : HUGE_VAL, p1 = half[1].found ? half[1].b.p_max : HUGE_VAL;
    int first = p1 > p0; /* the larger bound first; of equal ones the earlier */
    for (int k = 0; k < 2 && st == SL_OK; k++)
        if (held_range_known(r, h, &half[k == 0 ? first : 1 - first]) != SL_OK)
            st = r->status;
    for (int i = 0; i < 2; i++)
        sl_raceway_metric_free(half[i].own.k);
    return st;
}

/* a full bucket: its middle sample solved from the solver's own start, its edge scan made (its
 * figures its own load's alone, whatever piece holds the bucket), drawn and offered to the flexible
 * rings' candidates; the others known below the maxima so far, or bounded from it against them, or
 * held back (the bucket of the lowest bound bisected when the room is full) */
static void held_close(sl_raceway_stream_t *r)
{
    struct sl_raceway_held *h = r->held;
    if (h->n == 0 || r->status != SL_OK)
        return;
    sl_raceway_cycle_t *cy = r->cy;
    h->rep = h->n / 2;
    sl_raceway_result_t res;
    if (held_solve(r, h, h->rep, 0, &res, &h->rep_force_error) != SL_OK)
        return;
    h->rep_disp = res.disp;
    size_t k = h->s[h->rep].k;
    sl_trace_put(&cy->p_max, 0, k, h->s[h->rep].t, res.p_max, h->k0 % cy->p_max.per_bucket == 0);
    cycle_candidate(r, h->s[h->rep].phase, h->s[h->rep].t, &h->load[h->rep], k, &res); /* its frame: held_solve's */
    if (h->n <= 1 || known_range(r, h, 0, h->n)) { /* every load seen before, below the maxima: a repeating history's */
        h->n = 0;                                   /* bucket, before its cells are looked up (a hash each, not a cell) */
        return;
    }
    held_cells(r, h);
    if (h->n > 1 && h->n <= SL_RACEWAY_PASS_CELL_DIRECT + 1 && !known_range(r, h, 0, h->n)) { /* a few left: solved */
        for (size_t i = 0; i < h->n; i++) {
            double error;
            if (i != h->rep && !known_below(r, h, i) && held_solve(r, h, i, 1, &res, &error) != SL_OK)
                return;
        }
        h->n = 0;
        return;
    }
    if (h->n <= 1 || known_range(r, h, 0, h->n)) { /* every load seen before, below the maxima: no bound needed */
        h->n = 0;
        return;
    }
    const sl_raceway_model_t *m = &r->p->model;
    sl_raceway_metric_free(h->rep_near.k);
    h->rep_near.k = sl_raceway_metric_new(m, &h->rep_disp);
    sl_raceway_near_t b;
    int found = range_bound(r, h, 0, h->n, h->rep, &h->rep_near, h->rep_force_error, &b);
    if (found && below_maxima(r, &b)) {
        known_bounded(r, h, 0, h->n, &b);
        h->n = 0;
        return;
    }
    h->priority = found ? b.p_max : HUGE_VAL;
    struct sl_raceway_held *now = h; /* the one bisected now: this, or the held-back one of the lowest bound */
    if (r->n_deferred < SL_RACEWAY_PASS_DEFERRED && r->n_spare > 0) {
        r->deferred[r->n_deferred++] = h;
        r->held = r->spare[--r->n_spare];
        r->held->n = 0;
        return;
    }
    for (int i = 0; i < r->n_deferred; i++)
        if (r->deferred[i]->priority < now->priority) {
            struct sl_raceway_held *t = r->deferred[i];
            r->deferred[i] = now;
            now = t;
        }
    if (now != h)
        held_cells(r, now); /* a held-back bucket against the maxima now */
    if (held_range(r, now, 0, now->n, now->rep, &now->rep_disp, &now->rep_near, now->rep_force_error) != SL_OK)
        return;
    now->n = 0;
    r->held = now;
}

/* the cycle's end: the last bucket, then the held-back ones in decreasing bound against the final
 * maxima */
static void held_finish(sl_raceway_stream_t *r)
{
    held_close(r);
    while (r->n_deferred > 0 && r->status == SL_OK) {
        int top = 0;
        for (int i = 1; i < r->n_deferred; i++)
            if (r->deferred[i]->priority > r->deferred[top]->priority)
                top = i;
        struct sl_raceway_held *h = r->deferred[top];
        r->deferred[top] = r->deferred[--r->n_deferred];
        held_cells(r, h); /* against the maxima now */
        if (held_range(r, h, 0, h->n, h->rep, &h->rep_disp, &h->rep_near, h->rep_force_error) != SL_OK)
            return;
        h->n = 0;
        r->spare[r->n_spare++] = h;
    }
}

/* sample k held in the bucket being filled; the bucket closed at its last sample */
static void held_sample(sl_raceway_stream_t *r, const sl_ringload_sample_t *x, size_t k, const sl_raceway_load_t *load)
{
    struct sl_raceway_held *h = r->held;
    if (h->n == 0)
        h->k0 = k;
    if (h->frame) /* with a structure: where the load frame lies (raceway_flexible.c) */
        h->frame[h->n][0] = r->frame[0], h->frame[h->n][1] = r->frame[1];
    h->s[h->n] = (held_sample_t){x->info.t, x->info.phase, k};
    h->load[h->n++] = (sl_raceway_load_t){load->fa, load->fr, load->m, load->fr_t, 0.0};
    if ((k + 1) % r->per_bucket == 0 || k + 1 >= r->n_samples || h->n == h->cap)
        held_close(r);
}

/* the ring load of a sample as every candidate reads it (sl_raceway_pass_ring_load): the candidates'
 * streams take the same sample in turn, so the last one computed on this thread is kept and given
 * again for the same inputs (compared bit for bit) */
static _Thread_local struct {
    double in[8];
    sl_raceway_load_t load;
    int valid;
} shared_ring_load;

static void sample_ring_load(const sl_ringload_sample_t *x, sl_raceway_load_t *load)
{
    double in[8] = {x->fa, x->fr, x->m, x->lambda[0], x->lambda[1], x->lambda[2], x->lambda[3], x->lambda[4]};
    if (!shared_ring_load.valid || memcmp(in, shared_ring_load.in, sizeof in) != 0) {
        sl_raceway_pass_ring_load(x->fa, x->fr, x->m, x->lambda, &shared_ring_load.load);
        memcpy(shared_ring_load.in, in, sizeof in);
        shared_ring_load.valid = 1;
    }
    *load = shared_ring_load.load;
}

/* 1 when the cycle's truncation so far fails the check (push_check's pass): the reach only grows over
 * the samples, so it fails whatever follows */
static int truncation_fails(const sl_raceway_cycle_t *cy)
{
    return cy->truncation.valid && cy->truncation.result.reach > 1.0 + 1e-12;
}

/* a candidate wanted for its verdict alone stops its stream once the truncation fails it */
static int verdict_stops(const sl_raceway_stream_t *r)
{
    return r->want == SL_SIZING_RACEWAY_VERDICT && truncation_fails(r->cy);
}

/* sample k (at t, in phase, its working load) solved along the chain at fs x load and accumulated, or
 * (replay) solved and its damage step added only; x: the ring-load sample, for the life (NULL: a
 * study's held sample, which has none) */
static void chain_sample(sl_raceway_stream_t *r, const sl_ringload_sample_t *x, size_t k, double t, size_t phase,
                         const sl_raceway_load_t *load, int replay)
{
    sl_raceway_pass_t *p = r->p;
    sl_raceway_cycle_t *cy = r->cy;
    sl_raceway_load_t factored = sl_raceway_pass_factored(load, r->factor); /* every static check at fs x load */
    sl_raceway_result_t res;
    sl_diag_t d;
    sl_raceway_result_t before = {.disp = r->chain.warm};
    int had_prev = r->chain.have > 0;
    /* the floors leave the edge scan out, never change the displacement (raceway.h): a replay
     * screens every sample */
    double p_floor = replay ? HUGE_VAL : cy->governing.valid ? cy->governing.result.p_max : -HUGE_VAL;
    double reach_floor = replay ? HUGE_VAL : cy->truncation.valid ? cy->truncation.result.reach : -HUGE_VAL;
    if (r->want != SL_SIZING_RACEWAY_ALL && truncation_fails(cy)) /* failed: the reach is wanted no more */
        reach_floor = HUGE_VAL;
    if (chain_solve(&p->model, &r->chain, &factored, k, t, p_floor, reach_floor, &res, &d) != SL_OK) {
        r->status = SL_ECHECK;
        snprintf(r->message, sizeof r->message, "the raceway distribution at %.3g x the load at t = %.3f s (phase "
                 "'%.63s'): %.200s", r->factor, t, r->dc->cycle[r->c].phase[phase].name, d.message);
        return;
    }
    if (replay) {
        add_life(r, x, k, load, &res, had_prev ? &before : NULL);
        return;
    }
    cy->samples++;
    cy->solved++;
    if (res.iterations > cy->max_iterations)
        cy->max_iterations = res.iterations;
    sl_trace_put(&cy->p_max, 0, k, t, res.p_max, k == r->k_first || k % cy->p_max.per_bucket == 0);
    if (!cy->governing.valid || res.p_max > cy->governing.result.p_max)
        point_at(&cy->governing, r, phase, t, load, k, &res);
    cycle_candidate(r, phase, t, load, k, &res);
    if (has_edge(&p->model)) {
        if (!cy->truncation.valid || res.reach > cy->truncation.result.reach)
            point_at(&cy->truncation, r, phase, t, load, k, &res);
        r->stopped = verdict_stops(r);
    }
    if (x)
        add_life(r, x, k, load, &res, had_prev ? &before : NULL);
}

/* ---- a study's cycles held to their end, and the cycles solved before ---------------------- */

struct sl_raceway_hold {
    size_t n, cap;                       /* samples held, room (the cycle's samples) */
    double *t;
    size_t *phase;
    sl_raceway_load_t *load;             /* each one's working load */
};

/* a cycle solved before on this thread: what its figures are a function of, and the figures */
typedef struct {
    int used;
    sl_raceway_model_t model;
    double factor;
    int want;
    int screened;                        /* solved with the screen (sl_raceway_pass_set_study_screen) */
    size_t c;
    struct sl_raceway_hold samples;
    sl_raceway_cycle_t cy;               /* its p_max trace's buckets in trace (cy.p_max.b not kept) */
    sl_bucket_t *trace;
    int stopped;
} hold_entry_t;

static _Thread_local hold_entry_t hold_cache[SL_RACEWAY_PASS_CACHED];
static _Thread_local size_t hold_next; /* the entry the next cycle takes (the oldest) */
static _Thread_local size_t hold_hits;

static int hold_alloc(struct sl_raceway_hold *z, size_t cap)
{
    size_t m = cap ? cap : 1;
    z->n = 0;
    z->cap = cap;
    z->t = malloc(m * sizeof *z->t);
    z->phase = malloc(m * sizeof *z->phase);
    z->load = malloc(m * sizeof *z->load);
    return z->t && z->phase && z->load;
}

static void hold_release(struct sl_raceway_hold *z)
{
    free(z->t);
    free(z->phase);
    free(z->load);
    memset(z, 0, sizeof *z);
}

static struct sl_raceway_hold *hold_new(size_t cap)
{
    struct sl_raceway_hold *z = calloc(1, sizeof *z);
    if (z && !hold_alloc(z, cap)) {
        hold_release(z);
        free(z);
        return NULL;
    }
    return z;
}

static void hold_free(struct sl_raceway_hold *z)
{
    if (z)
        hold_release(z);
    free(z);
}

static void hold_put(struct sl_raceway_hold *z, double t, size_t phase, const sl_raceway_load_t *load)
{
    if (z->n == z->cap) /* more samples than the cycle has: never (the stream's count is the cycle's) */
        return;
    z->t[z->n] = t;
    z->phase[z->n] = phase;
    z->load[z->n++] = *load;
}

static int same_samples(const struct sl_raceway_hold *a, const struct sl_raceway_hold *b)
{
    return a->n == b->n && memcmp(a->t, b->t, a->n * sizeof *a->t) == 0 &&
           memcmp(a->phase, b->phase, a->n * sizeof *a->phase) == 0 &&
           memcmp(a->load, b->load, a->n * sizeof *a->load) == 0;
}

static size_t trace_buckets(const sl_trace_t *t)
{
    return t->n_cols * t->n_buckets;
}

/* the held cycle solved before on this thread, or NULL */
static const hold_entry_t *hold_find(const sl_raceway_stream_t *r)
{
    for (int i = 0; i < SL_RACEWAY_PASS_CACHED; i++) {
        const hold_entry_t *e = &hold_cache[i];
        if (e->used && e->c == r->c && e->want == r->want && e->screened == study_screen && memcmp(&e->factor, &r->factor, sizeof r->factor) == 0 &&
            e->cy.p_max.n_buckets == r->cy->p_max.n_buckets && e->cy.p_max.per_bucket == r->cy->p_max.per_bucket &&
            e->cy.p_max.n_cols == r->cy->p_max.n_cols && memcmp(&e->model, &r->p->model, sizeof e->model) == 0 &&
            same_samples(&e->samples, r->hold))
            return e;
    }
    return NULL;
}

/* the figures of a cycle solved before: its own p_max trace kept (the buckets copied into it), its
 * points named from this case */
static void hold_take(sl_raceway_stream_t *r, const hold_entry_t *e)
{
    sl_raceway_cycle_t *cy = r->cy;
    sl_trace_t own = cy->p_max;
    *cy = e->cy;
    cy->p_max = own;
    memcpy(own.b, e->trace, trace_buckets(&own) * sizeof *own.b);
    cy->p_max.used = e->cy.p_max.used;
    r->stopped = e->stopped;
    hold_hits++;
    if (cy->governing.valid)
        sl_raceway_point_name(&cy->governing, r->dc);
    if (cy->truncation.valid)
        sl_raceway_point_name(&cy->truncation, r->dc);
}

static void hold_entry_clear(hold_entry_t *e)
{
    hold_release(&e->samples);
    free(e->trace);
    memset(e, 0, sizeof *e);
}

/* the cycle just solved kept (in the place of the oldest); kept out when memory is short */
static void hold_keep(const sl_raceway_stream_t *r)
{
    hold_entry_t *e = &hold_cache[hold_next];
    hold_next = (hold_next + 1) % SL_RACEWAY_PASS_CACHED;
    hold_entry_clear(e);
    const struct sl_raceway_hold *z = r->hold;
    size_t nb = trace_buckets(&r->cy->p_max);
    if (!hold_alloc(&e->samples, z->n) || !(e->trace = malloc((nb ? nb : 1) * sizeof *e->trace))) {
        hold_entry_clear(e);
        return;
    }
    memcpy(e->samples.t, z->t, z->n * sizeof *z->t);
    memcpy(e->samples.phase, z->phase, z->n * sizeof *z->phase);
    memcpy(e->samples.load, z->load, z->n * sizeof *z->load);
    e->samples.n = z->n;
    memcpy(e->trace, r->cy->p_max.b, nb * sizeof *e->trace);
    e->model = r->p->model;
    e->factor = r->factor;
    e->want = r->want;
    e->screened = study_screen;
    e->c = r->c;
    e->cy = *r->cy;
    e->cy.p_max.b = NULL;
    e->stopped = r->stopped;
    e->used = 1;
}

void sl_raceway_pass_cache_clear(void)
{
    for (int i = 0; i < SL_RACEWAY_PASS_CACHED; i++)
        hold_entry_clear(&hold_cache[i]);
    hold_next = 0;
}

size_t sl_raceway_pass_cache_hits(void)
{
    return hold_hits;
}

/* the held samples solved along the chain in their order, as stream_sample solves them as they come */
static void hold_solve_every(sl_raceway_stream_t *r)
{
    const struct sl_raceway_hold *z = r->hold;
    for (size_t i = 0; i < z->n && r->status == SL_OK && !r->stopped; i++)
        chain_sample(r, NULL, r->k_first + i, z->t[i], z->phase[i], &z->load[i], 0);
}

/* ---- a study's held cycle screened (raceway_pass.h SL_RACEWAY_PASS_SCREEN_STRIDE) ---------- */

void sl_raceway_pass_set_study_screen(int on)
{
    study_screen = on != 0;
}

/* what the screen reads of a held cycle: the closed-form bounds (sl_raceway_bound at fs x load) of the
 * coarse samples, and there the solve's figures over them, and each solved sample's displacement */
typedef struct {
    double *key;                        /* every sample's: the closed form's DG03 Qmax, N (the bounds grow with it) */
    double *bound_p, *bound_reach;      /* coarse samples' */
    double *ratio_p, *ratio_reach;      /* coarse samples: p_max / bound_p, reach / bound_reach (NAN: none) */
    sl_raceway_displacement_t *disp;    /* solved samples' */
    unsigned char *coarse;              /* 1: a coarse sample (solved first) */
    size_t last[3];                     /* the last three coarse samples solved, the latest last */
    int n_last;                         /* of them (0..3), of the phase of the latest */
    size_t next;                        /* refining: the coarse sample that closes the interval (solved) */
    int refining;
} hold_screen_t;

static void screen_free(hold_screen_t *w)
{
    free(w->key);
    free(w->bound_p);
    free(w->bound_reach);
    free(w->ratio_p);
    free(w->ratio_reach);
    free(w->disp);
    free(w->coarse);
}

static int screen_alloc(hold_screen_t *w, size_t n)
{
    w->key = malloc(n * sizeof *w->key);
    w->bound_p = malloc(n * sizeof *w->bound_p);
    w->bound_reach = malloc(n * sizeof *w->bound_reach);
    w->ratio_p = malloc(n * sizeof *w->ratio_p);
    w->ratio_reach = malloc(n * sizeof *w->ratio_reach);
    w->disp = malloc(n * sizeof *w->disp);
    w->coarse = calloc(n, 1);
    return w->key && w->bound_p && w->bound_reach && w->ratio_p && w->ratio_reach && w->disp && w->coarse;
}

/* a figure over its closed-form bound (NAN where the bound is not positive: no estimate there) */
static double screen_ratio(double figure, double bound)
{
    return bound > 0.0 && isfinite(bound) && isfinite(figure) ? figure / bound : NAN;
}

/* d = the displacement at t of the parabola (Lagrange) through three solved samples' (tk increasing) */
static void screen_parabola(const sl_raceway_displacement_t *const v[3], const double tk[3], double t,
                            sl_raceway_displacement_t *d)
{
    d->axial = extrapolate((double[3]){v[0]->axial, v[1]->axial, v[2]->axial}, tk, t);
    d->radial = extrapolate((double[3]){v[0]->radial, v[1]->radial, v[2]->radial}, tk, t);
    d->tilt = extrapolate((double[3]){v[0]->tilt, v[1]->tilt, v[2]->tilt}, tk, t);
    d->radial_t = extrapolate((double[3]){v[0]->radial_t, v[1]->radial_t, v[2]->radial_t}, tk, t);
    d->tilt_t = extrapolate((double[3]){v[0]->tilt_t, v[1]->tilt_t, v[2]->tilt_t}, tk, t);
}

/* the start of held sample i's solve in the screen (any start converges to the same equilibrium, to the
 * solver's tolerance: the start changes the evaluations, not a figure beyond its rounding).  A refined
 * sample whose chain has fewer than three solves just before it: the parabola through the chain's two
 * last solves (its one and the coarse sample before the interval's start) and the coarse sample closing
 * the interval (an interpolation).  Else the chain's parabola where the three samples before were solved;
 * a coarse sample from the parabola through the last three coarse ones of its phase (the displacement
 * moves smoothly along a phase, the coarse samples a stride apart); else the last solve alone
 * (chain_start).  On the working cycle the mean evaluations a solve fall from 4.34 to 3.66 (coarse) and
 * 3.18 to 2.99 (refined), the same samples solved.  0: no start */
static int screen_start(const sl_raceway_stream_t *r, const hold_screen_t *w, size_t i,
                        sl_raceway_displacement_t *start)
{
    const struct sl_raceway_hold *z = r->hold;
    const sl_raceway_chain_t *c = &r->chain;
    size_t k = r->k_first + i;
    double t = z->t[i];
    int chain_parabola = c->have == 3 && c->k_warm + 1 == k;
    if (w->refining && !chain_parabola && c->have >= 1 && c->k_warm < k && w->next > i) {
        const sl_raceway_displacement_t *v0 = c->have >= 2 ? &c->before : NULL; /* have >= 2: consecutive */
        double t0 = c->have >= 2 ? c->t_before : 0.0;
        size_t a = c->k_warm - r->k_first, j = a;
        while (!v0 && j > 0 && !w->coarse[j - 1])
            j--;
        if (!v0 && j > 0 && z->phase[j - 1] == z->phase[a]) { /* the coarse sample before a, of its phase */
            v0 = &w->disp[j - 1];
            t0 = z->t[j - 1];
        }
        const double tk[3] = {t0, c->t_warm, z->t[w->next]};
        if (v0 && tk[0] < tk[1] && tk[1] < t && t < tk[2]) {
            const sl_raceway_displacement_t *const v[3] = {v0, &c->warm, &w->disp[w->next]};
            screen_parabola(v, tk, t, start);
            return 1;
        }
    }
    if (chain_parabola || w->refining)
        return chain_start(c, k, t, start);
    if (w->coarse[i] && w->n_last == 3 && z->phase[w->last[2]] == z->phase[i]) {
        const double tk[3] = {z->t[w->last[0]], z->t[w->last[1]], z->t[w->last[2]]};
        const sl_raceway_displacement_t *const v[3] = {&w->disp[w->last[0]], &w->disp[w->last[1]],
                                                       &w->disp[w->last[2]]};
        if (tk[0] < tk[1] && tk[1] < tk[2] && tk[2] < t) {
            screen_parabola(v, tk, t, start);
            return 1;
        }
    }
    return chain_start(c, k, t, start);
}

/* coarse sample i solved: the last three of its phase */
static void screen_keep_coarse(hold_screen_t *w, const struct sl_raceway_hold *z, size_t i)
{
    if (w->n_last > 0 && z->phase[w->last[2]] != z->phase[i])
        w->n_last = 0;
    w->last[0] = w->last[1];
    w->last[1] = w->last[2];
    w->last[2] = i;
    if (w->n_last < 3)
        w->n_last++;
}

/* held sample i solved along the chain at fs x load (floors: the edge scan left out below the maxima
 * so far, else made) and taken into the cycle's maxima (of equal values the earlier sample) */
static void screen_sample(sl_raceway_stream_t *r, hold_screen_t *w, size_t i, int floors)
{
    const struct sl_raceway_hold *z = r->hold;
    sl_raceway_pass_t *p = r->p;
    sl_raceway_cycle_t *cy = r->cy;
    size_t k = r->k_first + i;
    sl_raceway_load_t factored = sl_raceway_pass_factored(&z->load[i], r->factor); /* every static check at fs x load */
    double p_floor = floors && cy->governing.valid ? cy->governing.result.p_max : -HUGE_VAL;
    double reach_floor = floors && cy->truncation.valid ? cy->truncation.result.reach : -HUGE_VAL;
    if (r->want != SL_SIZING_RACEWAY_ALL && truncation_fails(cy)) /* failed: the reach is wanted no more */
        reach_floor = HUGE_VAL;
    sl_raceway_result_t res;
    sl_diag_t d;
    sl_raceway_displacement_t start;
    int st = sl_raceway_solve_study(&p->model, &factored, screen_start(r, w, i, &start) ? &start : NULL, p_floor,
                                       reach_floor, &res, &d);
    if (st == SL_OK)
        chain_push(&r->chain, k, z->t[i], &res.disp);
    if (st == SL_OK && w->coarse[i] && !w->refining)
        screen_keep_coarse(w, z, i);
    if (st != SL_OK) {
        r->status = SL_ECHECK;
        snprintf(r->message, sizeof r->message, "the raceway distribution at %.3g x the load at t = %.3f s (phase "
                 "'%.63s'): %.200s", r->factor, z->t[i], r->dc->cycle[r->c].phase[z->phase[i]].name, d.message);
        return;
    }
    if (w->coarse[i]) {
        w->ratio_p[i] = screen_ratio(res.p_max, w->bound_p[i]);
        w->ratio_reach[i] = res.reach_is_bound ? NAN : screen_ratio(res.reach, w->bound_reach[i]);
    }
    w->disp[i] = res.disp;
    cy->solved++;
    if (res.iterations > cy->max_iterations)
        cy->max_iterations = res.iterations;
    sl_trace_put(&cy->p_max, 0, k, z->t[i], res.p_max, i == 0); /* one bucket (a study draws nothing) */
    const sl_raceway_point_t *g = &cy->governing, *t = &cy->truncation;
    if (!g->valid || res.p_max > g->result.p_max || (res.p_max == g->result.p_max && k < g->sample))
        point_at(&cy->governing, r, z->phase[i], z->t[i], &z->load[i], k, &res);
    if (has_edge(&p->model)) {
        if (!t->valid || res.reach > t->result.reach || (res.reach == t->result.reach && k < t->sample))
            point_at(&cy->truncation, r, z->phase[i], z->t[i], &z->load[i], k, &res);
        r->stopped = verdict_stops(r);
    }
}

/* 1 when the samples strictly between coarse samples a < b may hold a maximum: where the figure over
 * its closed-form bound differs between a and b by more than half its margin (the ratio is not
 * smooth there: a phase's load changing its kind), or where the larger ratio of the two times the
 * interval's largest bound, widened by the margin, reaches the maximum so far; each of p_max and,
 * with an edge while the reach is wanted, the reach (raceway_pass.h SL_RACEWAY_PASS_SCREEN_*) */
/* an interval between coarse samples: the closed-form bounds of its sample of the largest DG03 Qmax
 * (the largest of its samples': they grow with it) and its estimate of p_max (the order they are
 * refined in) */
typedef struct {
    size_t a, b;
    double bound_p, bound_reach;
    double estimate;
} screen_interval_t;

static int screen_interval_open(const sl_raceway_stream_t *r, const hold_screen_t *w, const screen_interval_t *v)
{
    const sl_raceway_cycle_t *cy = r->cy;
    const double margin = SL_RACEWAY_PASS_SCREEN_MARGIN;
    size_t a = v->a, b = v->b;
    double bp = v->bound_p, br = v->bound_reach;
    double pa = w->ratio_p[a], pb = w->ratio_p[b];
    if (!(isfinite(pa) && isfinite(pb)) || fabs(pa - pb) > 0.5 * margin * max2(pa, pb))
        return 1;
    if (!cy->governing.valid || max2(pa, pb) * bp * (1.0 + margin) >= cy->governing.result.p_max)
        return 1;
    int reach_wanted = has_edge(&r->p->model) && r->want != SL_SIZING_RACEWAY_SAFETY_ONLY &&
                       !(r->want != SL_SIZING_RACEWAY_ALL && truncation_fails(cy));
    if (!reach_wanted)
        return 0;
    const double margin_reach = SL_RACEWAY_PASS_SCREEN_REACH_MARGIN;
    double ra = w->ratio_reach[a], rb = w->ratio_reach[b];
    if (!(isfinite(ra) && isfinite(rb)) || fabs(ra - rb) > 0.5 * margin_reach * max2(ra, rb))
        return 1;
    return !cy->truncation.valid || max2(ra, rb) * br * (1.0 + margin_reach) >= cy->truncation.result.reach;
}


static int by_estimate(const void *x, const void *y)
{
    const screen_interval_t *u = x, *v = y;
    return u->estimate > v->estimate ? -1 : u->estimate < v->estimate ? 1 : (u->a > v->a) - (u->a < v->a);
}

/* the samples between coarse a and b solved in their order, the chain started from a's solve */
static void screen_refine(sl_raceway_stream_t *r, hold_screen_t *w, size_t a, size_t b)
{
    r->chain.have = 1;
    r->chain.warm = w->disp[a];
    r->chain.t_warm = r->hold->t[a];
    r->chain.k_warm = r->k_first + a;
    w->refining = 1;
    w->next = b;
    for (size_t i = a + 1; i < b && r->status == SL_OK && !r->stopped; i++)
        screen_sample(r, w, i, 1);
}

/* the closed-form bounds of p_max and reach at fs x the working load */
static void screen_bound(const sl_raceway_stream_t *r, const sl_raceway_load_t *load, double *p, double *reach)
{
    sl_raceway_load_t f = sl_raceway_pass_factored(load, r->factor);
    sl_raceway_bound_t b;
    sl_raceway_bound(&r->p->model, &f, &b);
    *p = b.p_max;
    *reach = b.reach;
}

/* the coarse samples: the first and last of the cycle and of each phase, and every stride-th */
static void screen_mark_coarse(const struct sl_raceway_hold *z, unsigned char *coarse)
{
    for (size_t i = 0; i < z->n; i++)
        if (i % SL_RACEWAY_PASS_SCREEN_STRIDE == 0 || i + 1 == z->n || (i > 0 && z->phase[i] != z->phase[i - 1]) ||
            (i + 1 < z->n && z->phase[i + 1] != z->phase[i]))
            coarse[i] = 1;
}

/* the held cycle screened: the coarse samples solved along their chain (the edge scan made), then the
 * intervals between them that may hold a maximum (screen_interval_open), in decreasing estimate, each
 * tested again against the maxima as they rise; 0 when memory is short (every sample solved) */
static int hold_solve_screened(sl_raceway_stream_t *r)
{
    const struct sl_raceway_hold *z = r->hold;
    size_t n = z->n, n_int = 0;
    hold_screen_t w = {0};
    screen_interval_t *iv = malloc((n ? n : 1) * sizeof *iv);
    if (!iv || !screen_alloc(&w, n ? n : 1)) {
        free(iv);
        screen_free(&w);
        return 0;
    }
    screen_mark_coarse(z, w.coarse);
    const sl_raceway_geometry_t *g = &r->p->model.g;
    double k_fa = sl_raceway_dg03_qmax(g, &(sl_raceway_load_t){1.0, 0.0, 0.0, 0.0, 0.0}); /* DG03's Qmax per N */
    double k_fr = sl_raceway_dg03_qmax(g, &(sl_raceway_load_t){0.0, 1.0, 0.0, 0.0, 0.0});
    double k_m = sl_raceway_dg03_qmax(g, &(sl_raceway_load_t){0.0, 0.0, 1.0, 0.0, 0.0}); /* per N m */
    for (size_t i = 0; i < n; i++) {
        const sl_raceway_load_t *f = &z->load[i]; /* |Fr| and |M| as vectors, as sl_raceway_bound takes them */
        double fr = f->fr_t == 0.0 ? fabs(f->fr) : hypot(f->fr, f->fr_t), m = f->m_t == 0.0 ? fabs(f->m) : hypot(f->m, f->m_t);
        w.key[i] = k_fa * fabs(f->fa) + k_fr * fr + k_m * m;
        if (w.coarse[i])
            screen_bound(r, &z->load[i], &w.bound_p[i], &w.bound_reach[i]);
    }
    for (size_t i = 0; i < n && r->status == SL_OK && !r->stopped; i++)
        if (w.coarse[i])
            screen_sample(r, &w, i, 0);
    for (size_t a = 0, b = 1; b < n; b++) {
        if (!w.coarse[b])
            continue;
        if (b > a + 1) {
            size_t top = a + 1;
            for (size_t i = a + 2; i < b; i++)
                if (w.key[i] > w.key[top])
                    top = i;
            screen_interval_t *v = &iv[n_int++];
            *v = (screen_interval_t){.a = a, .b = b};
            screen_bound(r, &z->load[top], &v->bound_p, &v->bound_reach);
            double e = fmax(w.ratio_p[a], w.ratio_p[b]) * v->bound_p;
            v->estimate = isnan(e) ? HUGE_VAL : e; /* no estimate: refined first */
        }
        a = b;
    }
    qsort(iv, n_int, sizeof *iv, by_estimate);
    for (size_t j = 0; j < n_int && r->status == SL_OK && !r->stopped; j++)
        if (screen_interval_open(r, &w, &iv[j]))
            screen_refine(r, &w, iv[j].a, iv[j].b);
    r->cy->samples += n; /* seen: solved or screened out */
    free(iv);
    screen_free(&w);
    return 1;
}

/* the held samples solved: screened (a study's figures within SL_RACEWAY_PASS_SCREEN_BOUND of every
 * sample's), or every one along the chain */
static void hold_solve(sl_raceway_stream_t *r)
{
    if (study_screen && r->hold->n >= 3 * SL_RACEWAY_PASS_SCREEN_STRIDE && hold_solve_screened(r)) {
        r->screened = 1;
        return;
    }
    hold_solve_every(r);
}

/* sample k: solved and accumulated, or (replay) solved and its damage step added only */
static void stream_sample(sl_raceway_stream_t *r, const sl_ringload_sample_t *x, size_t k, int replay)
{
    if (r->status != SL_OK || r->stopped)
        return;
    sl_raceway_pass_t *p = r->p;
    sl_raceway_cycle_t *cy = r->cy;
    sl_raceway_load_t load;
    sample_ring_load(x, &load); /* Fr and M as vectors in the ring plane */
    if (p->acc->collect) { /* the load frame of the flexible rings' candidates */
        sl_raceway_pass_load_frame(x->lambda, x->q[0], r->frame);
        if (!r->direction_known) r->frame[0] = 0.0; /* not measured: M at the boom's side, as given loads */
    }
    if (r->bucketed && replay) { /* a bucketed piece replays nothing (sl_raceway_stream_replays): never reached */
        r->status = SL_EINVAL;
        snprintf(r->message, sizeof r->message, "the bucketed raceway pass of a long cycle replays no sample");
        return;
    }
    if (r->bucketed) {
        cy->samples++;
        if (r->with_life)
            bucket_life(r, x, k, &load);
        held_sample(r, x, k, &load);
        return;
    }
    if (r->hold) { /* a study's sample (never a replay: one piece), solved at the cycle's end */
        hold_put(r->hold, x->info.t, x->info.phase, &load);
        return;
    }
    chain_sample(r, x, k, x->info.t, x->info.phase, &load, replay);
}

void sl_raceway_stream_sample(sl_raceway_stream_t *r, const sl_ringload_sample_t *x, size_t k)
{
    stream_sample(r, x, k, 0);
}

void sl_raceway_stream_replay(sl_raceway_stream_t *r, const sl_ringload_sample_t *x, size_t k)
{
    stream_sample(r, x, k, 1);
}

int sl_raceway_stream_replays(const sl_raceway_stream_t *r)
{
    return r && !r->bucketed;
}

void sl_raceway_stream_pause(sl_raceway_stream_t *r)
{
    if (r && r->bucketed && r->status == SL_OK)
        held_finish(r);
}

/* the bucketed life of b (the piece after a's samples) joined onto a's: the step into b's head and
 * the close of a's open bucket at it, as one stream makes them at that sample, then b's buckets
 * (exact sums) and b's open bucket */
static void bucket_join(sl_raceway_stream_t *a, const sl_raceway_stream_t *b)
{
    if (b->head && a->cy->samples > 0) {
        bucket_step(a, b->k_first, fabs(b->head_q1 - a->prev_q1));
        bucket_node(a, b->k_first, &b->head_load);
    }
    for (int i = 0; i < 8; i++)
        sl_xsum_merge(&a->damage_sum[i], &b->damage_sum[i]);
    a->node_k = b->node_k;
    a->node_load = b->node_load;
    a->node_rate_valid = b->node_rate_valid;
    memcpy(a->node_rate, b->node_rate, sizeof a->node_rate);
    a->roll = b->roll;
    a->roll_late = b->roll_late;
    a->prev_q1 = b->prev_q1;
}

/* a's point takes b's where b's value is strictly larger (b's samples come after a's: of equal
 * values the earlier is kept, as one stream keeps the first) */
static void point_join(sl_raceway_point_t *a, const sl_raceway_point_t *b, int by_reach)
{
    if (!b->valid)
        return;
    double va = by_reach ? a->result.reach : a->result.p_max, vb = by_reach ? b->result.reach : b->result.p_max;
    if (!a->valid || vb > va)
        *a = *b;
}

void sl_raceway_stream_join(sl_raceway_stream_t *a, const sl_raceway_stream_t *b)
{
    if ((a->hold || b->hold) && a->status == SL_OK) { /* a study's cycle is one piece (its k0 is 0) */
        a->status = SL_EINTERNAL;
        snprintf(a->message, sizeof a->message, "a study's held raceway samples do not join another piece's");
    }
    if (a->status == SL_OK && b->status != SL_OK) {
        a->status = b->status;
        memcpy(a->message, b->message, sizeof a->message);
    }
    sl_raceway_cycle_t *x = a->cy;
    const sl_raceway_cycle_t *y = b->cy;
    if (a->bucketed && a->with_life && y->samples > 0) /* before a's counts grow: it reads whether a has samples */
        bucket_join(a, b);
    x->samples += y->samples;
    x->solved += y->solved;
    x->cell_dismissed += y->cell_dismissed;
    x->cells += y->cells;
    a->stopped = a->stopped || b->stopped;
    if (y->max_iterations > x->max_iterations)
        x->max_iterations = y->max_iterations;
    point_join(&x->governing, &y->governing, 0);
    sl_raceway_candidates_t *to = &a->candidates;
    for (int i = 0; i < b->candidates.n; i++) { /* b's candidates into a's, by the same rule */
        const sl_raceway_point_t *c = &b->candidates.point[i];
        int at = candidate_slot(to->point, to->n, a->n_samples, candidate_key(c->phase, c->sample, a->n_samples),
                                c->result.p_max, c->sample);
        if (at < 0) continue;
        if (at == to->n) to->n++;
        to->point[at] = *c;
    }
    if (has_edge(&a->p->model))
        point_join(&x->truncation, &y->truncation, 1);
    sl_trace_join(&x->p_max, &y->p_max, b->k_first);
    if (y->samples > 0 && !a->bucketed) /* b's sum runs from the cycle's first sample, through a's */
        memcpy(a->damage, b->damage, sizeof a->damage);
}

int sl_raceway_stream_end(sl_raceway_stream_t *r, const char *bearing, sl_diag_t *diag)
{
    if (r->bucketed && r->status == SL_OK)
        held_finish(r);
    const hold_entry_t *before = study_cache && r->hold && r->status == SL_OK ? hold_find(r) : NULL;
    if (r->hold && r->status == SL_OK && !before)
        hold_solve(r);
    if (r->status != SL_OK)
        return sl_diag_set(diag, r->status, r->dc->path, 0, "sizing of bearing '%s' in cycle '%s': %s", bearing,
                           r->dc->cycle[r->c].name, r->message);
    sl_raceway_cycle_t *cy = r->cy;
    if (before) {
        hold_take(r, before); /* its case check too */
    } else {
        cy->valid = cy->governing.valid;
        /* the case check is wanted only of a candidate that may pass and whose figures are given */
        cy->partial = r->want == SL_SIZING_RACEWAY_SAFETY_ONLY || (r->want != SL_SIZING_RACEWAY_ALL && truncation_fails(cy));
        for (int i = 0; i < r->candidates.n; i++)
            sl_raceway_point_name(&r->candidates.point[i], r->dc);
        if (cy->valid && r->p->model.g.core_yield > 0.0 && !cy->partial) {
            sl_diag_t d;
            /* a screened cycle's figures are within the screen's bound anyway: its case check to that accuracy */
            int (*check)(const sl_raceway_model_t *, const sl_raceway_result_t *, sl_raceway_case_t *, sl_diag_t *) =
                r->screened ? sl_raceway_case_check_study : sl_raceway_case_check;
            cy->has_case = check(&r->p->model, &cy->governing.result, &cy->case_check, &d) == SL_OK;
        }
        if (study_cache && r->hold)
            hold_keep(r);
    }
    for (int i = 0; i < 8; i++)
        cy->damage[i] = r->bucketed ? sl_xsum_value(&r->damage_sum[i]) : r->damage[i];
    sl_raceway_cycle_t *to = &r->p->cycle[r->c]; /* the figures move to the candidate */
    sl_trace_clear(&to->p_max);
    *to = *cy;
    memset(cy, 0, sizeof *cy);
    if (r->p->acc->collect) /* and the cycle's candidates to its running state */
        r->p->acc->cycle[r->c] = r->candidates;
    memset(&r->candidates, 0, sizeof r->candidates);
    return SL_OK;
}

void sl_raceway_stream_free(sl_raceway_stream_t *r)
{
    if (!r)
        return;
    sl_trace_clear(&r->own.p_max);
    held_free(r->held);
    hold_free(r->hold);
    known_free(r->known);
    cells_free(r->cells);
    for (int i = 0; i < r->n_deferred; i++)
        held_free(r->deferred[i]);
    for (int i = 0; i < r->n_spare; i++)
        held_free(r->spare[i]);
    free(r);
}

void sl_raceway_pass_take_cycle(sl_raceway_pass_t *to, sl_raceway_pass_t *from, size_t c)
{
    if (!to || !from || to == from || c >= to->n_cycles || c >= from->n_cycles)
        return;
    sl_trace_clear(&to->cycle[c].p_max);
    to->cycle[c] = from->cycle[c];
    memset(&from->cycle[c], 0, sizeof from->cycle[c]);
    if (to->acc->collect && from->acc->collect) { /* the same bearing: both or neither */
        to->acc->cycle[c] = from->acc->cycle[c];
        memset(&from->acc->cycle[c], 0, sizeof from->acc->cycle[c]);
    }
}

/* ---- the load cases, spectra, diagram, life and checks ------------------------------------- */

/* the pass's candidates for the flexible rings: the SL_RACEWAY_PASS_CANDIDATES largest utilisations
 * (of equal ones the first considered), each point once */
static void pass_candidate(sl_raceway_pass_t *p, const sl_raceway_point_t *pt)
{
    sl_raceway_candidates_t *list = &p->acc->pass;
    if (!p->acc->collect || !pt->valid)
        return;
    double u = 1.0 / pt->result.safety_load;
    int low = -1;
    for (int i = 0; i < list->n; i++) {
        const sl_raceway_point_t *c = &list->point[i];
        if (pt->at_sample ? c->at_sample && c->cycle == pt->cycle && c->sample == pt->sample
                          : !c->at_sample && strcmp(c->source, pt->source) == 0)
            return; /* a cycle's governing point is also its candidate */
        if (low < 0 || 1.0 / c->result.safety_load < 1.0 / list->point[low].result.safety_load) low = i;
    }
    if (list->n < SL_RACEWAY_PASS_CANDIDATES)
        list->point[list->n++] = *pt;
    else if (u > 1.0 / list->point[low].result.safety_load)
        list->point[low] = *pt;
}

/* the governing points: by utilisation (pressure), by p_max (the case check), by reach */
static void consider(sl_raceway_pass_t *p, const sl_raceway_point_t *pt, int for_truncation)
{
    if (!pt->valid)
        return;
    if (for_truncation) {
        if (!p->truncation.valid || pt->result.reach > p->truncation.result.reach)
            p->truncation = *pt;
        return;
    }
    pass_candidate(p, pt);
    /* the results are at factor x load: (p_max / p_lim)^3 is the utilisation itself */
    double u = 1.0 / pt->result.safety_load, u_best = p->pressure.valid ? 1.0 / p->pressure.result.safety_load : 0.0;
    if (!p->pressure.valid || u > u_best)
        p->pressure = *pt;
    if (!p->peak.valid || pt->result.p_max > p->peak.result.p_max)
        p->peak = *pt;
}

/* one load point outside the cycles: solved at factor x its working load, with its reach,
 * considered for all three */
static int solve_point(sl_raceway_pass_t *p, const char *source, const sl_raceway_load_t *load,
                       const double frame[2], double factor, sl_raceway_displacement_t *warm, int *have_warm,
                       sl_raceway_point_t *pt, sl_diag_t *diag)
{
    memset(pt, 0, sizeof *pt);
    sl_raceway_load_t factored = sl_raceway_pass_factored(load, factor);
    int st = sl_raceway_solve(&p->model, &factored, *have_warm ? warm : NULL, &pt->result, diag);
    if (st != SL_OK)
        return st;
    *warm = pt->result.disp;
    *have_warm = 1;
    pt->valid = 1;
    snprintf(pt->source, sizeof pt->source, "%s", source);
    pt->fa = load->fa;
    pt->fr = load->fr;
    pt->fr_t = load->fr_t;
    pt->m = load->m;
    pt->direction = frame[0];
    pt->slew = frame[1];
    pt->factor = factor;
    consider(p, pt, 0);
    consider(p, pt, 1);
    return SL_OK;
}

/* the damage per hour a spectrum row adds to each raceway at its working load */
static int row_damage(sl_raceway_pass_t *p, const sl_raceway_load_t *load, double rev_h, double damage[8],
                      sl_diag_t *diag)
{
    sl_raceway_result_t res;
    int st = sl_raceway_solve(&p->model, load, NULL, &res, diag);
    if (st != SL_OK)
        return st;
    double rate[8];
    life_rate(&p->model, &res.disp, rate);
    for (int i = 0; i < 8; i++)
        damage[i] = rev_h * rate[i]; /* revolutions per hour / life */
    return SL_OK;
}

/* a spectrum row gives |Fr| and |M| without their directions: both senses of Fr against the side M
 * presses down are solved (the static checks take the worse); the life takes the sense of the
 * larger damage */
static int spectrum_row(sl_raceway_pass_t *p, const sl_spectrum_t *sp, size_t r, const sl_use_t *use, double factor,
                        int with_life, sl_raceway_displacement_t *warm, int *have_warm, double *damage_h,
                        sl_diag_t *diag)
{
    const sl_spectrum_row_t *row = &sp->row[r];
    double best[8] = {0}, best_sum = -1.0;
    for (int sense = 0; sense < 2; sense++) {
        sl_raceway_load_t load = {row->fa, sense ? -row->fr : row->fr, row->m, 0.0, 0.0};
        char source[192];
        snprintf(source, sizeof source, "spectrum '%.63s', row %zu%s", sp->name, r + 1,
                 sense ? " (Fr away from the side M presses)" : "");
        sl_raceway_point_t pt;
        static const double frame[2] = {0.0, 0.0}; /* a spectrum's row: no direction, M at the boom's side */
        int st = solve_point(p, source, &load, frame, factor, warm, have_warm, &pt, diag);
        if (st == SL_OK && with_life) {
            double d[8], sum = 0.0;
            st = row_damage(p, &load, use->share * row->revolutions_per_hour, d, diag);
            for (int i = 0; i < 8; i++)
                sum += d[i];
            if (st == SL_OK && sum > best_sum) {
                best_sum = sum;
                memcpy(best, d, sizeof best);
            }
        }
        if (st != SL_OK)
            return st;
        if (row->fr == 0.0)
            break; /* one sense only */
    }
    for (int i = 0; i < 8 && with_life; i++)
        damage_h[i] += best[i];
    return SL_OK;
}

/* the spectrum rows (fs, and their revolutions for the life) and the load cases (their fstat) */
static int static_points(const sl_dutycycle_t *dc, sl_sizing_t *s, double *damage_h, sl_diag_t *diag)
{
    sl_raceway_pass_t *p = s->raceway;
    const char *name = s->bearing->name;
    sl_raceway_displacement_t warm;
    int have_warm = 0, st;
    char source[192], why[256];
    for (size_t u = 0; u < dc->duty.n_uses; u++) {
        const sl_use_t *use = &dc->duty.use[u];
        if (use->cycle != (size_t)-1 || use->spectrum >= dc->n_spectra)
            continue; /* a cycle's use */
        const sl_spectrum_t *sp = &dc->spectrum[use->spectrum];
        for (size_t r = 0; r < sp->n_rows; r++) {
            st = spectrum_row(p, sp, r, use, dc->duty.application_factor, !s->acc->study, &warm, &have_warm, damage_h, diag);
            if (st != SL_OK) {
                snprintf(why, sizeof why, "%.200s", diag ? diag->message : "");
                return sl_diag_set(diag, st, dc->path, 0, "sizing of bearing '%s': spectrum '%.63s', row %zu: %s",
                                   name, sp->name, r + 1, why);
            }
        }
    }
    for (size_t k = 0; k < dc->n_loadcases; k++) {
        const sl_loadcase_t *lc = &dc->loadcase[k];
        sl_loadcase_load_t l;
        sl_raceway_point_t pt;
        snprintf(source, sizeof source, "load case '%.63s'", lc->name);
        st = sl_loadcase_ring_load(&dc->machine, lc, &l, diag);
        sl_raceway_load_t load;
        if (st == SL_OK) {
            sl_raceway_pass_ring_load(l.fa, l.fr, l.m, l.lambda, &load); /* Fr against M: the case's moment-angle */
            double frame[2] = {0.0, 0.0}; /* given loads: M at the boom's side, q1 = 0; a pose's from its lambda */
            if (lc->kind == SL_LOADCASE_POSE && lc->q) sl_raceway_pass_load_frame(l.lambda, lc->q[0], frame);
            st = solve_point(p, source, &load, frame, lc->fstat, &warm, &have_warm, &pt, diag);
        }
        if (st != SL_OK) {
            snprintf(why, sizeof why, "%.200s", diag ? diag->message : "");
            return sl_diag_set(diag, st, dc->path, 0, "sizing of bearing '%s': %s: %s", name, source, why);
        }
    }
    return SL_OK;
}

/* the limiting load diagram from the geometry at Fr = 0: for Fa from 0 to the axial limit, the
 * largest M at the criterion (sl_raceway_limit_moment: bisection on M with the solver) */
static int limit_line(sl_raceway_model_t *m, sl_raceway_limit_t criterion, double *fa, double *mm, sl_diag_t *diag)
{
    double fa_end;
    int st = sl_raceway_limit_axial(m, criterion, &fa_end, diag);
    for (int i = 0; st == SL_OK && i < SL_RACEWAY_PASS_LIMIT_POINTS; i++) {
        fa[i] = fa_end * (double)i / (double)(SL_RACEWAY_PASS_LIMIT_POINTS - 1);
        st = sl_raceway_limit_moment(m, fa[i], criterion, &mm[i], diag);
    }
    return st;
}

static int limit_diagram(const sl_dutycycle_t *dc, sl_sizing_t *s, sl_diag_t *diag)
{
    sl_raceway_pass_t *p = s->raceway;
    char why[256];
    double fs = dc->duty.application_factor;
    int st = limit_line(&p->model, SL_RACEWAY_LIMIT_PRESSURE, p->limit_fa, p->limit_m_pressure, diag);
    if (st == SL_OK && has_edge(&p->model)) {
        st = limit_line(&p->model, SL_RACEWAY_LIMIT_TRUNCATION, p->limit_fa_truncation, p->limit_m_truncation, diag);
        p->has_truncation_limit = st == SL_OK;
    }
    /* the checks' lines: the working loads whose fs x load is on a limit line, i.e. the line / fs */
    for (int i = 0; st == SL_OK && i < SL_RACEWAY_PASS_LIMIT_POINTS; i++) {
        p->limit_fa_required[i] = p->limit_fa[i] / fs;
        p->limit_m_required[i] = p->limit_m_pressure[i] / fs;
        p->limit_fa_truncation_required[i] = p->limit_fa_truncation[i] / fs;
        p->limit_m_truncation_required[i] = p->limit_m_truncation[i] / fs;
    }
    if (st != SL_OK) {
        snprintf(why, sizeof why, "%.200s", diag ? diag->message : "");
        return sl_diag_set(diag, st, dc->path, 0, "sizing of bearing '%s': the limiting load diagram from the "
                           "raceway: %s", s->bearing->name, why);
    }
    p->n_limit = SL_RACEWAY_PASS_LIMIT_POINTS;
    return SL_OK;
}

/* the life of each raceway over the duty from its damage per hour, combined by Lundberg and
 * Palmgren's 10/9 (raceway.h), beside the closed form L10 = 10^6 (Ca/Pe)^p / rev per h */
static void life_over_duty(sl_sizing_t *s, const double *damage_h)
{
    sl_raceway_pass_t *p = s->raceway;
    double inv = 0.0;
    for (int i = 0; i < 8; i++) {
        p->raceway_hours[i] = damage_h[i] > 0.0 ? 1.0 / damage_h[i] : INFINITY;
        if (damage_h[i] > 0.0)
            inv += pow(p->raceway_hours[i], -10.0 / 9.0); /* L = (sum L_k^(-10/9))^(-9/10) */
    }
    p->l10r_hours = inv > 0.0 ? pow(inv, -0.9) : INFINITY;
    double pe = s->equivalent_load, rev_h = s->revolutions_per_hour;
    p->l10_closed_hours = pe > 0.0 && rev_h > 0.0 ? 1e6 * pow(s->ratings.ca / pe, s->ratings.life_exponent) / rev_h
                                                   : INFINITY; /* ISO 281: L10 = (C/P)^p */
    p->life_difference = isfinite(p->l10r_hours) && isfinite(p->l10_closed_hours)
                             ? (p->l10r_hours / p->l10_closed_hours - 1.0) * 100.0 : NAN;
}

void sl_raceway_pass_governed_by(sl_check_t *c, const sl_dutycycle_t *dc, const sl_raceway_pass_governing_t *g)
{
    if (!c)
        return;
    if (g->at_sample) {
        snprintf(c->where, sizeof c->where, "%.63s / %.63s, t = %.2f s", dc->cycle[g->cycle].name,
                 dc->cycle[g->cycle].phase[g->phase].name, g->time);
        c->at_sample = 1;
        c->cycle = g->cycle;
        c->phase = g->phase;
        c->sample = g->sample;
        c->time = g->time;
    } else {
        snprintf(c->where, sizeof c->where, "%.159s", g->source);
    }
    snprintf(c->source, sizeof c->source, "%s", g->source);
    c->has_loads = 1;
    c->fa = g->fa;
    c->fr = hypot(g->fr, g->fr_t); /* |Fr| as every check gives it; its direction is in the raceway's points */
    c->m = g->m;
    c->factor = g->factor;
}

/* the governing point of a check: its sample or its source, and its load */
static void governed_by(sl_check_t *c, const sl_dutycycle_t *dc, const sl_raceway_point_t *pt)
{
    if (pt->valid)
        sl_raceway_pass_governed_by(c, dc, &(sl_raceway_pass_governing_t){pt->source, pt->at_sample, pt->cycle,
                                    pt->phase, pt->sample, pt->time, pt->fa, pt->fr, pt->fr_t, pt->m, pt->factor});
}

static void raceway_checks(const sl_dutycycle_t *dc, sl_sizing_t *s)
{
    sl_raceway_pass_t *p = s->raceway;
    const sl_raceway_geometry_t *g = &p->model.g;
    char basis[256];
    if (p->pressure.valid) {
        const sl_raceway_point_t *pt = &p->pressure;
        double sl = pt->result.safety_load; /* (p_lim / p_max)^3 at fs x load */
        snprintf(basis, sizeof basis, "load distribution (%s, exact Hertz) at fs x load: p_max <= p_lim, as "
                 "the safety on the load fs (p_lim/p_max)^3 >= fs (ISO 76 basis); p_lim %.0f MPa, p_max %.0f MPa; every "
                 "sample, spectrum row and load case", p->flexible ? "flexible rings on this structure" : "rigid rings",
                 p->model.p_limit * 1e-6, pt->result.p_max * 1e-6);
        sl_check_t *c = sl_sizing_push_check(s, SL_CHECK_RACEWAY_PRESSURE, "raceway contact pressure (distribution)",
                                   pt->factor * sl, pt->factor, "", isfinite(sl) ? 1.0 / sl : 0.0, basis);
        governed_by(c, dc, pt);
    }
    if (has_edge(&p->model) && p->truncation.valid) {
        const sl_raceway_point_t *pt = &p->truncation;
        snprintf(basis, sizeof basis, "(alpha + asin(2a/Dw)) / edge angle, the largest over every contact, at %.3g x "
                 "the load; edges inner %.1f deg, outer %.1f deg; largest excess %.3g mm%s", pt->factor,
                 g->edge_angle_inner * 180.0 / SL_PI, g->edge_angle_outer * 180.0 / SL_PI,
                 pt->result.truncation * 1e3, p->flexible ? "; flexible rings on this structure" : "");
        sl_check_t *c = sl_sizing_push_check(s, SL_CHECK_RACEWAY_TRUNCATION, "raceway truncation (ellipse / edge)",
                                   pt->result.reach, 1.0, "", pt->result.reach, basis);
        governed_by(c, dc, pt);
    }
    if (p->has_case && g->case_depth > 0.0) {
        const sl_raceway_case_t *k = &p->case_check;
        snprintf(basis, sizeof basis, "Tresca shear on the contact axis (Hertz pressure, Boussinesq) reaches the "
                 "core's Rp0.2/2 = %.0f MPa; max %.0f MPa at %.2f mm; at the largest p_max %.0f MPa (%.3g x load)%s",
                 k->tau_core * 1e-6, k->tau_max * 1e-6, k->z_tau_max * 1e3, p->peak.result.p_max * 1e-6,
                 p->peak.factor, p->flexible ? "; flexible rings on this structure" : "");
        sl_check_t *c = sl_sizing_push_check(s, SL_CHECK_RACEWAY_CASE_DEPTH, "raceway case depth (case-core)",
                                   k->required_depth, k->given_depth, "m", k->required_depth / k->given_depth, basis);
        governed_by(c, dc, &p->peak);
    } else {
        size_t depth = s->n_checks;
        sl_sizing_add_not_verified(s, SL_CHECK_RACEWAY_CASE_DEPTH, "raceway case depth (case-core)",
                                   g->case_depth > 0.0 ? "the core strength (<raceway> core-strength)"
                                                       : "the case depth and core strength (<raceway> case-depth, "
                                                         "core-strength)");
        if (s->n_checks > depth) /* the unit of its kind: a depth */
            snprintf(s->check[depth].unit, sizeof s->check[depth].unit, "m");
    }
    if (!has_edge(&p->model))
        sl_sizing_add_not_verified(s, SL_CHECK_RACEWAY_TRUNCATION, "raceway truncation (ellipse / edge)",
                                   "the raceway's edge angles (<raceway> edge-angle-inner, edge-angle-outer)");
}

/* the closed-form static checks become labelled cross-checks; the verdict is taken again */
static void closed_form_cross_checks(sl_sizing_t *s)
{
    s->pass = 1;
    for (size_t k = 0; k < s->n_checks; k++) {
        sl_check_t *c = &s->check[k];
        if (sl_sizing_check_replaced_by_raceway(c)) {
            char name[sizeof c->name];
            snprintf(name, sizeof name, "%s", c->name);
            snprintf(c->name, sizeof c->name, "%.90s (cross-check)", name);
            c->cross_check = 1;
        }
        if (!c->cross_check && !c->not_verified && !c->pass)
            s->pass = 0;
    }
}

/* the Tresca shear on the axis of the peak contact from the surface down to the deeper of
 * 1.25 x the required depth, 1.25 x the given depth and 4 z(tau_max) */
static int case_profile(sl_raceway_pass_t *p)
{
    const sl_raceway_result_t *r = &p->peak.result;
    const sl_raceway_case_t *c = &p->case_check;
    double z_end = fmax(1.25 * fmax(c->required_depth, c->given_depth), 4.0 * c->z_tau_max);
    for (int i = 0; i < SL_RACEWAY_PASS_CASE_POINTS; i++)
        p->case_z[i] = z_end * (double)(i + 1) / (double)SL_RACEWAY_PASS_CASE_POINTS;
    return sl_raceway_axis_shear_profile(r->p_max, r->a, r->b, p->model.g.poisson_ratio, p->case_z, p->case_tau,
                                         SL_RACEWAY_PASS_CASE_POINTS);
}

int sl_raceway_pass_finish(const sl_dutycycle_t *dc, sl_sizing_t *s, sl_diag_t *diag)
{
    sl_raceway_pass_t *p = s->raceway;
    double damage_h[8] = {0};
    s->acc->raceway_partial = 0;
    for (size_t c = 0; c < p->n_cycles; c++)
        s->acc->raceway_partial = s->acc->raceway_partial || (s->cycle[c].in_duty && p->cycle[c].partial);
    for (size_t c = 0; c < p->n_cycles; c++) {
        sl_raceway_cycle_t *cy = &p->cycle[c];
        if (!s->cycle[c].in_duty || !cy->valid)
            continue;
        consider(p, &cy->governing, 0);
        consider(p, &cy->truncation, 1);
        for (int i = 0; p->acc->collect && i < p->acc->cycle[c].n; i++)
            pass_candidate(p, &p->acc->cycle[c].point[i]);
        double w = sl_sizing_cycles_per_hour(dc, c);
        for (int i = 0; i < 8; i++)
            damage_h[i] += w * cy->damage[i];
    }
    int st = static_points(dc, s, damage_h, diag);
    if (st != SL_OK)
        return st;
    if (p->pressure.valid)
        sl_raceway_elements(&p->model, &p->pressure.result.disp, p->q1, p->q2, p->alpha1, p->alpha2);
    const sl_raceway_cycle_t *held = p->peak.at_sample ? &p->cycle[p->peak.cycle] : NULL;
    if (held && held->has_case && held->governing.sample == p->peak.sample) { /* that cycle's governing point */
        p->case_check = held->case_check;
        p->has_case = 1;
    } else if (p->peak.valid && p->model.g.core_yield > 0.0 && !s->acc->raceway_partial) {
        sl_diag_t d;
        p->has_case = sl_raceway_case_check(&p->model, &p->peak.result, &p->case_check, &d) == SL_OK;
    }
    if ((st = sl_raceway_pass_flexible(dc, s, diag)) != SL_OK) /* with this structure (issue 27) */
        return st;
    /* the shear profile for the report (drawn: not in a study), down past both depths */
    if (!s->acc->study && p->has_case && p->peak.result.p_max > 0.0 && case_profile(p) != SL_OK)
        return sl_diag_set(diag, SL_ENOMEM, dc->path, 0, "sizing of bearing '%s': out of memory for the shear "
                           "profile", s->bearing->name);
    if (!s->acc->study && (st = limit_diagram(dc, s, diag)) != SL_OK) /* drawn, not checked */
        return st;
    if (!s->acc->study)
        life_over_duty(s, damage_h);
    else {
        p->l10r_hours = p->l10_closed_hours = p->life_difference = NAN;
        for (int i = 0; i < 8; i++)
            p->raceway_hours[i] = NAN;
    }
    raceway_checks(dc, s);
    closed_form_cross_checks(s);
    char text[256];
    snprintf(text, sizeof text, "raceway given: the static verdict is the load distribution's (raceway_pressure%s%s); "
             "C0a/P0 or the maker's curve is shown as a cross-check", has_edge(&p->model) ? ", raceway_truncation" : "",
             p->has_case && p->model.g.case_depth > 0.0 ? ", raceway_case_depth" : "");
    sl_sizing_note(s, text);
    if (isfinite(p->life_difference)) {
        int curve = dc->duty.life_basis == SL_LIFE_SERVICE_CURVE;
        snprintf(text, sizeof text, "life from the element loads (ISO/TS 16281 style, Qc from Ca %.4g kN, information): "
                 "L10r %.4g h against the closed form L10 %.4g h (%+.1f %%: the loaded contact angles and the "
                 "distribution); the verdict takes %s", s->ratings.ca * 1e-3, p->l10r_hours, p->l10_closed_hours,
                 p->life_difference, curve ? "the maker's service-life curve" : "the closed form");
        sl_sizing_note(s, text);
        size_t per = 0;
        for (size_t c = 0; c < p->n_cycles; c++)
            if (s->cycle[c].in_duty && p->cycle[c].valid && p->cycle[c].bucket_samples > per)
                per = p->cycle[c].bucket_samples;
        if (per > 0) {
            snprintf(text, sizeof text, "element-load life on a long cycle (%zu samples a time bucket): integrated per bucket from solves "
                     "at its ends, within %.0e of every sample solved (measured: working cycle 1e5, 1e6 samples; "
                     "measured case at 20 x its rate, a noisy record)", per, SL_RACEWAY_PASS_LIFE_BOUND);
            sl_sizing_note(s, text);
        }
    }
    return SL_OK;
}
