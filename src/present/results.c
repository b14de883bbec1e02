/* SPDX-License-Identifier: Apache-2.0 */
/* results.c — the JSON results file and the result tables (CSVs).  Keys and columns are an
 * interface: change them only together with SL_RESULTS_SCHEMA_VERSION and
 * standards/results.schema.json.  Numbers are the shortest text that reads back to the same
 * double (numfmt.h, C locale).
 *
 * Units.  JSON: every real-valued quantity is {"value": number, "unit": "U"} in coherent SI
 * units (json_quantity); CSV: every numeric column is named NAME_UNIT (t_s, M_Nm, qd1_rad_s,
 * revolution_rate_1_s: the unit with spaces dropped, "/" as "_" and "^" dropped), a
 * dimensionless column has no suffix (kappa), and a column whose unit changes from row to
 * row (a check's value and limit, a peak) has no suffix and a "unit" column beside it.  In a
 * CSV an empty numeric field is a value that does not exist (an infinite life: no rolling). */
#include "results.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fatigue.h"
#include "lubrication.h"
#include "numfmt.h"
#include "raceway_result.h"
#include "roller_result.h"
#include "output.h"
#include "sha256.h"
#include "signals.h"
#include "base.h"

/* The JSON writer: a NaN anywhere, or an infinity where none is meaningful, makes the whole
 * file an internal error (it is never published); the first such key is named. */
typedef struct {
    FILE *f;
    const char *bad_key;   /* the first key whose number was not finite, NULL when none */
} json_t;

static void json_string(json_t *j, const char *s)
{
    size_t size = 3 * strlen(s) + 1; /* an invalid byte becomes U+FFFD, 3 bytes */
    char *clean = malloc(size);
    if (!clean) {
        j->bad_key = j->bad_key ? j->bad_key : "(out of memory for a text)";
        return;
    }
    sl_output_utf8(clean, size, s); /* a file name need not be UTF-8; JSON must be */
    FILE *f = j->f;
    fputc('"', f);
    for (const char *c = clean; *c; c++) {
        unsigned char u = (unsigned char)*c;
        if (u == '"' || u == '\\') fprintf(f, "\\%c", u);
        else if (u < 0x20 || u == 0x7f) fprintf(f, "\\u%04x", u);
        else fputc(u, f);
    }
    fputc('"', f);
    free(clean);
}

/* a number that must be finite (shortest round-trip text, numfmt.h) */
static void json_finite(json_t *j, const char *key, double v)
{
    if (!isfinite(v) && !j->bad_key)
        j->bad_key = key;
    char buf[SL_NUMFMT_SIZE];
    sl_numfmt(buf, isfinite(v) ? v : 0.0);
    fputs(buf, j->f);
}

/* a number where infinity means none (no rolling, no load): null; NaN is an error */
static void json_number(json_t *j, const char *key, double v)
{
    if (isfinite(v) || isnan(v))
        json_finite(j, key, v);
    else
        fprintf(j->f, "null");
}

/* The one unit convention of the file: every real-valued quantity is an object
 * {"value": number, "unit": "SI unit"} — coherent SI units without prefixes (m, N, N m, s,
 * rad, rad/s, 1/s, m^2/s, m^3; "1" for a dimensionless figure).  Integer counts and indices
 * (samples, sample, schema_version) are bare integers.  scale converts the program's own
 * unit to the SI unit written; inf_null: an infinity is written as a null value (none). */
static void json_quantity(json_t *j, const char *key, double v, double scale, const char *unit, int inf_null,
                          const char *after)
{
    fprintf(j->f, "\"%s\": {\"value\": ", key);
    if (inf_null)
        json_number(j, key, isfinite(v) ? v * scale : v);
    else
        json_finite(j, key, isfinite(v) ? v * scale : v);
    fprintf(j->f, ", \"unit\": \"%s\"}%s", unit, after);
}

/* "key": quantity that must be finite, in its SI unit already */
static void json_field(json_t *j, const char *key, double v, const char *unit, const char *after)
{
    json_quantity(j, key, v, 1.0, unit, 0, after);
}

static void json_extremes(json_t *j, const char *name, const char *unit, const sl_peak_t *p, int last)
{
    fprintf(j->f, "        \"%s\": {", name);
    json_field(j, "min", p->min, unit, ", ");
    json_field(j, "t_min", p->t_min, "s", ", ");
    json_field(j, "max", p->max, unit, ", ");
    json_field(j, "t_max", p->t_max, "s", "}");
    fprintf(j->f, "%s\n", last ? "" : ",");
}

/* the SI unit of a check's figures and the factor from the check's own unit ("" is a
 * dimensionless figure, "h" a life in hours) */
const char *sl_results_check_unit(const sl_check_t *c, double *scale)
{
    *scale = 1.0;
    if (c->unit[0] == '\0')
        return "1";
    if (strcmp(c->unit, "h") == 0) {
        *scale = 3600.0;
        return "s";
    }
    if (strcmp(c->unit, "1/h") == 0) { /* a rate per operating hour, in SI per second */
        *scale = 1.0 / 3600.0;
        return "1/s";
    }
    return c->unit;
}

static void write_check(json_t *j, const sl_dutycycle_t *dc, const sl_check_t *c, const char *detail, int last)
{
    FILE *f = j->f;
    double scale;
    const char *unit = sl_results_check_unit(c, &scale);
    fprintf(f, "          {\"id\": \"%s\", \"name\": ", c->id);
    json_string(j, c->name);
    if (detail) {
        fprintf(f, ", \"detail\": ");
        json_string(j, detail);
    }
    fprintf(f, ", ");
    if (c->not_verified) { /* could not be made: no figures, never a pass */
        fprintf(f, "\"value\": {\"value\": null, \"unit\": \"%s\"}, \"limit\": {\"value\": null, \"unit\": \"%s\"}, "
                "\"utilisation\": {\"value\": null, \"unit\": \"1\"}, ", unit, unit);
    } else {
        json_quantity(j, "value", c->value, scale, unit, 1, ", ");
        json_quantity(j, "limit", c->limit, scale, unit, 1, ", ");
        json_quantity(j, "utilisation", c->utilisation, 1.0, "1", 1, ", ");
    }
    fprintf(f, "\"pass\": %s,%s%s\n           \"where\": ", c->pass ? "true" : "false",
            c->cross_check ? " \"cross_check\": true," : "", c->not_verified ? " \"not_verified\": true," : "");
    json_string(j, c->where);
    if (c->at_sample) {
        fprintf(f, ", \"cycle\": ");
        json_string(j, dc->cycle[c->cycle].name);
        fprintf(f, ", \"phase\": ");
        json_string(j, dc->cycle[c->cycle].phase[c->phase].name);
        fprintf(f, ", ");
        json_field(j, "time", c->time, "s", ", ");
        fprintf(f, "\"sample\": %zu", c->sample);
    } else {
        fprintf(f, ", \"cycle\": null, \"phase\": null, \"time\": null, \"sample\": null");
    }
    fprintf(f, ",\n           \"basis\": ");
    json_string(j, c->basis);
    if (c->has_loads) { /* the governing load combination: signed ring load, the factor applied */
        fprintf(f, ",\n           \"governing_loads\": {\"source\": ");
        json_string(j, c->source);
        fprintf(f, ", ");
        json_field(j, "Fa", c->fa, "N", ", ");
        json_field(j, "Fr", c->fr, "N", ", ");
        json_field(j, "M", c->m, "N m", ", ");
        json_field(j, "factor", c->factor, "1", "}");
    } else {
        fprintf(f, ",\n           \"governing_loads\": null");
    }
    fprintf(f, "}%s\n", last ? "" : ",");
}

static void write_structure(json_t *j, const sl_report_t *run)
{
    fprintf(j->f, "  \"structure_checks\": [\n");
    for (size_t k = 0; run->structure && k < run->structure->n_checks; k++)
        write_check(j, run->dutycycle, &run->structure->check[k], run->dutycycle->detail[k].name,
                    k + 1 == run->structure->n_checks);
    fprintf(j->f, "  ],\n");
}


static void write_lubrication_json(json_t *j, const sl_lube_sizing_t *l)
{
    FILE *f = j->f;
    fprintf(f, "      \"lubrication\": {\n        ");
    json_quantity(j, "n_effective", l->n_effective, 2.0 * SL_PI / 60.0, "rad/s", 0, ", ");
    json_quantity(j, "nu", l->nu, 1e-6, "m^2/s", 0, ", ");
    json_quantity(j, "nu1", l->nu1, 1e-6, "m^2/s", 1, ",\n        ");
    json_field(j, "kappa", l->kappa, "1", ", \"regime\": ");
    json_string(j, sl_lube_regime(l->kappa));
    fprintf(f, ",\n        ");
    json_field(j, "e_C", l->ec, "1", ", ");
    json_field(j, "x", l->x, "1", ", ");
    json_field(j, "a_iso_at_kappa", l->a_iso_at_kappa, "1", ",\n        ");
    /* a film that was not computed (no geometry, a ring that never turns) is null, never 0 */
    json_quantity(j, "h_min", l->has_film ? l->h_min : INFINITY, 1.0, "m", 1, ", ");
    json_quantity(j, "lambda_min", l->has_film ? l->lambda_min : INFINITY, 1.0, "1", 1, ",\n        ");
    json_field(j, "grease_per_interval", l->grease_per_interval, "m^3", ", ");
    json_quantity(j, "relubrication_interval", l->relubrication_hours, 3600.0, "s", 0, ",\n        \"relubrication_basis\": ");
    json_string(j, l->relubrication_basis);
    fprintf(f, "},\n");
}

/* a solved point's head: its source, its working ring load and the factor at it (raceway, roller) */
static void write_point_load(json_t *j, const char *source, double fa, double fr, double fr_t, double m, double factor)
{
    fprintf(j->f, "{\"source\": ");
    json_string(j, source);
    fprintf(j->f, ", ");
    json_field(j, "Fa", fa, "N", ", ");
    json_field(j, "Fr", fr, "N", ", ");
    json_field(j, "Fr_across", fr_t, "N", ", ");
    json_field(j, "M", m, "N m", ", ");
    json_field(j, "factor", factor, "1", ",\n          ");
}

/* a solved load point of the raceway: its source, load and most loaded contact */
static void write_raceway_point(json_t *j, const sl_raceway_pass_t *p, const sl_raceway_point_t *pt, const char *key,
                                const char *after)
{
    FILE *f = j->f;
    const sl_raceway_result_t *r = &pt->result;
    fprintf(f, "        \"%s\": ", key);
    if (!pt->valid) {
        fprintf(f, "null%s", after);
        return;
    }
    write_point_load(j, pt->source, pt->fa, pt->fr, pt->fr_t, pt->m, pt->factor);
    json_field(j, "q_max", r->q_max, "N", ", ");
    fprintf(f, "\"q_max_element\": %d, \"q_max_row\": %d, \"q_max_pair\": %d, ", r->q_max_ball % p->model.g.balls,
            r->q_max_ball / p->model.g.balls, r->q_max_pair);
    json_field(j, "q_max_psi", r->q_max_psi, "rad", ", ");
    json_field(j, "contact_angle", r->contact_angle, "rad", ",\n          ");
    json_field(j, "p_max", r->p_max, "Pa", ", ");
    fprintf(f, "\"p_max_ring\": \"%s\", ", r->p_max_outer ? "outer" : "inner");
    json_field(j, "a", r->a, "m", ", ");
    json_field(j, "b", r->b, "m", ", ");
    json_field(j, "tau0", r->tau0, "Pa", ", ");
    json_field(j, "z0", r->z0, "m", ",\n          ");
    json_quantity(j, "load_safety", r->safety_load, 1.0, "1", 1, ", ");
    fprintf(f, "\"truncated\": %s, ", r->truncated ? "true" : "false");
    json_field(j, "truncation", r->truncation, "m", ", ");
    json_field(j, "edge_reach", pt->result.reach, "1", ",\n          \"displacement\": {");
    json_field(j, "axial", r->disp.axial, "m", ", ");
    json_field(j, "radial", r->disp.radial, "m", ", ");
    json_field(j, "tilt", r->disp.tilt, "rad", "}}");
    fprintf(f, "%s", after);
}

/* a line of the computed limiting load diagram: its (Fa, M) points */
static void write_limit_line(json_t *j, const char *key, const double *fa, const double *m, size_t n, int present,
                             const char *after)
{
    fprintf(j->f, "          \"%s\": ", key);
    if (!present) {
        fprintf(j->f, "null%s", after);
        return;
    }
    fprintf(j->f, "[");
    for (size_t k = 0; k < n; k++) {
        fprintf(j->f, "{");
        json_field(j, "Fa", fa[k], "N", ", ");
        json_field(j, "M", m[k], "N m", k + 1 < n ? "}, " : "}");
    }
    fprintf(j->f, "]%s", after);
}

/* the limiting load diagram's opening and its pressure and required lines (raceway, roller) */
static void write_limit_diagram(json_t *j, const double *fa, const double *m, const double *fa_required,
                                const double *m_required, size_t n, const char *after)
{
    fprintf(j->f, "        \"limit_diagram\": {\n");
    write_limit_line(j, "pressure", fa, m, n, n > 0, ",\n");
    write_limit_line(j, "required", fa_required, m_required, n, n > 0, after);
}

/* the life from the distribution against the closed form's (hours; difference in %, null when none) */
static void write_life_head(json_t *j, double l10r_hours, double l10_closed_hours, double difference,
                            const char *after)
{
    json_quantity(j, "L10r_life", l10r_hours, 3600.0, "s", 1, ", ");
    json_quantity(j, "closed_form_L10_life", l10_closed_hours, 3600.0, "s", 1, ", ");
    json_quantity(j, "difference", isnan(difference) ? INFINITY : difference * 0.01, 1.0, "1", 1, after);
}

/* a cycle's entry of the raceway's or the roller's "cycles" through its governing sample */
static void write_cycle_head(json_t *j, int *first, const char *name, size_t sample)
{
    fprintf(j->f, "%s\n          {\"cycle\": ", *first ? "" : ",");
    *first = 0;
    json_string(j, name);
    fprintf(j->f, ", \"sample\": %zu, ", sample);
}

/* with a <structure>: the flexible rings' figures (raceway_flexible.c) and the bolts on them */
static void write_flexible_json(json_t *j, const sl_sizing_t *s)
{
    const sl_raceway_pass_t *p = s->raceway;
    FILE *f = j->f;
    double rigid = p->flexible_rigid_q_max;
    fprintf(f, "        \"flexible\": {");
    json_field(j, "q_max", p->pressure.result.q_max, "N", ", ");
    json_field(j, "q_max_rigid", rigid, "N", ", ");
    json_field(j, "ratio", rigid > 0.0 ? p->pressure.result.q_max / rigid : 1.0, "1", ", ");
    fprintf(f, "\"governing_moved\": %s, \"rigid_governing\": ", p->flexible_moved ? "true" : "false");
    json_string(j, p->flexible_rigid_source);
    fprintf(f, ", ");
    json_field(j, "deflection_max", p->flexible_deflection, "m", ",\n          \"bolts\": [");
    int first = 1;
    for (int k = 0; k < 2; k++) {
        if (!s->bolt_flexible[k])
            continue;
        double force = k ? s->bolt2_force_max : s->bolt_force_max, r = s->bolt_rigid_max[k];
        fprintf(f, "%s{\"ring\": ", first ? "" : ", ");
        json_string(j, k ? s->bearing->bolts2.ring : s->bearing->bolt_ring);
        fprintf(f, ", ");
        json_field(j, "force", force, "N", ", ");
        json_field(j, "force_rigid", r, "N", ", ");
        json_field(j, "ratio", r > 0.0 ? force / r : 1.0, "1", ", \"lift_off\": ");
        if (s->bolt_lift_known[k]) {
            fprintf(f, "{");
            json_field(j, "arc", s->bolt_lift_arc[k], "rad", ", ");
            json_field(j, "longest", s->bolt_lift_span[k], "rad", ", ");
            json_field(j, "centre", s->bolt_lift_centre[k], "rad", ", ");
            json_quantity(j, "opening_force", s->bolt_lift_open[k], 1.0, "N", 1, ", ");
            json_field(j, "force", s->bolt_lift_force[k], "N", ", ");
            json_field(j, "force_linear", s->bolt_lift_force_linear[k], "N", ", ");
            fprintf(f, "\"iterated\": %s", s->bolt_lift_iterated[k] ? "true" : "false");
            if (s->bolt_lift_block[k]) /* a condensed ring's bolt block: linear, an open face not redistributed */
                fprintf(f, ", \"redistribution_verified\": %s", s->bolt_lift_arc[k] > 0.0 ? "false" : "true");
            fprintf(f, "}}");
        } else {
            fprintf(f, "null}");
        }
        first = 0;
    }
    fprintf(f, "]},\n");
}

/* the raceway load distribution of a candidate (raceway_pass.h) */
static void write_raceway_json(json_t *j, const sl_dutycycle_t *dc, const sl_sizing_t *s)
{
    const sl_raceway_pass_t *p = s->raceway;
    FILE *f = j->f;
    fprintf(f, "      \"raceway\": {\n        ");
    json_field(j, "p_limit", p->model.p_limit, "Pa", ", ");
    fprintf(f, "\"elements\": %d, \"rows\": %d,\n", p->model.g.balls, p->model.rows);
    if (p->flexible)
        write_flexible_json(j, s);
    write_raceway_point(j, p, &p->pressure, "governing", ",\n");
    write_raceway_point(j, p, &p->peak, "peak", ",\n");
    write_raceway_point(j, p, &p->truncation, "truncation", ",\n");
    fprintf(f, "        \"case_check\": ");
    if (p->has_case) {
        const sl_raceway_case_t *c = &p->case_check;
        fprintf(f, "{");
        json_field(j, "required_depth", c->required_depth, "m", ", ");
        json_quantity(j, "given_depth", c->given_depth > 0.0 ? c->given_depth : INFINITY, 1.0, "m", 1, ", ");
        json_field(j, "tau_max", c->tau_max, "Pa", ", ");
        json_field(j, "z_tau_max", c->z_tau_max, "m", ", ");
        json_field(j, "tau_core", c->tau_core, "Pa", "},\n");
    } else {
        fprintf(f, "null,\n");
    }
    write_limit_diagram(j, p->limit_fa, p->limit_m_pressure, p->limit_fa_required, p->limit_m_required, p->n_limit,
                        ",\n");
    write_limit_line(j, "truncation", p->limit_fa_truncation, p->limit_m_truncation, p->n_limit,
                     p->has_truncation_limit, ",\n");
    write_limit_line(j, "truncation_required", p->limit_fa_truncation_required, p->limit_m_truncation_required,
                     p->n_limit, p->has_truncation_limit, "},\n        \"life\": {");
    write_life_head(j, p->l10r_hours, p->l10_closed_hours, p->life_difference, ", ");
    json_quantity(j, "contact_rating_basis_Ca", s->ratings.ca, 1.0, "N", 1, ", ");
    fprintf(f, "\"verdict_uses\": \"%s\"},\n        \"cycles\": [",
            dc->duty.life_basis == SL_LIFE_SERVICE_CURVE ? "service_curve" : "closed_form");
    int first = 1;
    for (size_t c = 0; c < p->n_cycles; c++) {
        const sl_raceway_cycle_t *cy = &p->cycle[c];
        if (!cy->valid)
            continue;
        write_cycle_head(j, &first, dc->cycle[c].name, cy->governing.sample);
        json_field(j, "time", cy->governing.time, "s", ", ");
        json_field(j, "p_max", cy->governing.result.p_max, "Pa", ", ");
        json_field(j, "q_max", cy->governing.result.q_max, "N", ", ");
        json_field(j, "edge_reach", cy->truncation.valid ? cy->truncation.result.reach : 0.0, "1", ", ");
        json_quantity(j, "required_case_depth", cy->has_case ? cy->case_check.required_depth : INFINITY, 1.0, "m", 1,
                      "}");
    }
    fprintf(f, "%s]},\n", first ? "" : "\n        ");
}

/* numbers (SI, finite) as a bare JSON array: the element and slice loads of a row */
static void json_array(json_t *j, const char *key, const double *v, size_t n)
{
    fprintf(j->f, "\"%s\": [", key);
    for (size_t k = 0; k < n; k++) {
        if (k)
            fprintf(j->f, ", ");
        json_finite(j, key, v[k]);
    }
    fprintf(j->f, "]");
}

/* the roller raceway's case-core check per row at its governing slice (roller_pass.h) */
static void write_roller_case_json(json_t *j, const sl_roller_pass_t *p)
{
    FILE *f = j->f;
    fprintf(f, "        \"case_depth\": ");
    if (p->case_governing < 0) {
        fprintf(f, "null,\n");
        return;
    }
    fprintf(f, "{\"decides\": %d, \"rows\": [", p->case_governing + 1);
    int first = 1;
    for (int r = 0; r < p->model.rows; r++) {
        const sl_roller_case_t *k = &p->case_row[r];
        if (k->row != r)
            continue;
        fprintf(f, "%s\n          {\"row\": %d, ", first ? "" : ",", r + 1);
        first = 0;
        json_field(j, "line_load", k->line_load, "N/m", ", ");
        json_field(j, "p0", k->p0, "Pa", ", ");
        json_field(j, "half_width", k->b, "m", ", ");
        json_field(j, "tau_max", k->c.tau_max, "Pa", ", ");
        json_field(j, "z_tau_max", k->c.z_tau_max, "m", ",\n           ");
        json_field(j, "tau_orthogonal", k->tau_ortho, "Pa", ", ");
        json_field(j, "z_orthogonal", k->z_ortho, "m", ", ");
        json_field(j, "required_depth", k->c.required_depth, "m", ", ");
        json_field(j, "given_depth", k->c.given_depth, "m", "}");
    }
    fprintf(f, "]},\n");
}

/* the closed form against the distribution on the same bearing (roller_pass.h, the report's annex) */
static void write_roller_closed_json(json_t *j, const sl_roller_pass_t *p)
{
    FILE *f = j->f;
    fprintf(f, "        \"closed_forms\": ");
    if (!p->annex_valid) {
        fprintf(f, "null}},\n");
        return;
    }
    fprintf(f, "{\"closed_form\": \"%s\", ", p->annex_curve ? "maker_curve" : "generic_p0");
    json_field(j, "safety_distribution", p->annex_safety_dist, "1", ", ");
    json_field(j, "safety_closed_form", p->annex_safety_closed, "1", ",\n          ");
    json_field(j, "Fa_alone_distribution", p->annex_fa_dist, "N", ", ");
    json_field(j, "Fa_alone_closed_form", p->annex_fa_closed, "N", ", ");
    json_field(j, "M_alone_distribution", p->annex_m_dist, "N m", ", ");
    json_field(j, "M_alone_closed_form", p->annex_m_closed, "N m", ",\n          ");
    json_field(j, "k_distribution", p->annex_k_dist, "1", ", ");
    json_field(j, "k_closed_form", p->annex_k_closed, "1", ", ");
    json_quantity(j, "k_rigid_no_play", isnan(p->annex_k_rigid) ? INFINITY : p->annex_k_rigid, 1.0, "1", 1, "}},\n");
}

/* the roller raceway load distribution of a candidate (roller_pass.h), per row */
static void write_roller_json(json_t *j, const sl_dutycycle_t *dc, const sl_sizing_t *s)
{
    static const char *const kinds[] = {"axial", "retaining", "radial", "crossed"};
    static const char *const profiles[] = {"straight", "crowned", "logarithmic"};
    const sl_roller_pass_t *p = s->roller;
    const sl_roller_model_t *m = &p->model;
    const sl_roller_point_t *pt = &p->pressure;
    const sl_roller_result_t *r = &pt->result;
    FILE *f = j->f;
    fprintf(f, "      \"roller_raceway\": {\n        \"arrangement\": \"%s\", \"profile\": \"%s\", \"slices_per_roller\": %d, ",
            m->g.arrangement == SL_ROLLER_CROSSED ? "crossed" : "three_row", profiles[m->g.profile], m->slices);
    json_field(j, "p_limit", m->p_limit, "Pa", ",\n        \"governing\": ");
    if (!pt->valid) {
        fprintf(f, "null,\n");
    } else {
        write_point_load(j, pt->source, pt->fa, pt->fr, pt->fr_t, pt->m, pt->factor);
        json_field(j, "p_max", r->p_max, "Pa", ", ");
        fprintf(f, "\"p_max_row\": %d, ", r->p_max_row + 1);
        json_field(j, "q_max", r->q_max, "N", ", ");
        json_quantity(j, "load_safety", r->safety_load, 1.0, "1", 1, ", ");
        json_field(j, "pea_closed_form", p->pea_closed, "N", ",\n          \"displacement\": {");
        json_field(j, "axial", r->disp.axial, "m", ", ");
        json_field(j, "radial", r->disp.radial, "m", ", ");
        json_field(j, "tilt", r->disp.tilt, "rad", ", ");
        json_field(j, "radial_across", r->disp.radial_t, "m", ", ");
        json_field(j, "tilt_across", r->disp.tilt_t, "rad", "}},\n");
    }
    fprintf(f, "        \"rows\": [");
    for (int k = 0; k < m->rows; k++) {
        const sl_roller_row_model_t *w = &m->row[k];
        const sl_roller_row_result_t *o = &r->row[k];
        fprintf(f, "%s\n          {\"row\": %d, \"kind\": \"%s\", \"rollers\": %d, \"loaded\": %d, ", k ? "," : "", k + 1,
                kinds[w->kind], w->z, pt->valid ? o->loaded : 0);
        json_field(j, "roller_diameter", m->g.row[k].roller_diameter, "m", ", ");
        json_field(j, "effective_length", w->lwe, "m", ", ");
        json_field(j, "pitch_diameter", m->g.row[k].pitch_diameter, "m", ",\n           ");
        json_field(j, "q_max", pt->valid ? o->q_max : 0.0, "N", ", ");
        fprintf(f, "\"q_max_index\": %d, ", pt->valid ? o->q_max_roller : 0);
        json_field(j, "q_max_psi", pt->valid ? o->q_max_psi : 0.0, "rad", ", ");
        json_field(j, "line_load_max", pt->valid ? o->line_max : 0.0, "N/m", ", ");
        json_field(j, "p_max", pt->valid ? o->p_max : 0.0, "Pa", ",\n           ");
        json_field(j, "Fa", pt->valid ? o->fa : 0.0, "N", ", ");
        json_field(j, "Fr", pt->valid ? o->fr : 0.0, "N", ", ");
        json_field(j, "M", pt->valid ? o->m : 0.0, "N m", ", \"unit_of_loads\": \"N\", ");
        json_array(j, "roller_loads", p->q[k], pt->valid ? (size_t)w->z : 0);
        fprintf(f, "}");
    }
    fprintf(f, "],\n        \"slices\": ");
    if (pt->valid) {
        fprintf(f, "{\"row\": %d, \"roller\": %d, \"unit_of_loads\": \"N\", \"unit_of_pressures\": \"Pa\", ",
                p->slice_row + 1, p->slice_roller);
        json_array(j, "loads", p->slice_q, (size_t)m->slices);
        fprintf(f, ", ");
        json_array(j, "pressures", p->slice_p, (size_t)m->slices);
        fprintf(f, "},\n");
    } else {
        fprintf(f, "null,\n");
    }
    write_limit_diagram(j, p->limit_fa, p->limit_m_pressure, p->limit_fa_required, p->limit_m_required, p->n_limit,
                        "},\n        \"life\": {");
    write_life_head(j, p->l10r_hours, p->l10_closed_hours, p->life_difference, ",\n          \"raceways\": [");
    int nr = m->g.arrangement == SL_ROLLER_CROSSED ? 4 : 6;
    for (int k = 0; k < nr; k++) {
        fprintf(f, "%s{\"raceway\": %d, ", k ? ", " : "", k + 1);
        json_quantity(j, "life", p->raceway_hours[k], 3600.0, "s", 1, "}");
    }
    fprintf(f, "], \"verdict_uses\": \"%s\"},\n        \"cycles\": [",
            dc->duty.life_basis == SL_LIFE_SERVICE_CURVE ? "service_curve" : "closed_form");
    int first = 1;
    for (size_t c = 0; c < p->n_cycles; c++) {
        const sl_roller_cycle_t *cy = &p->cycle[c];
        if (!cy->valid)
            continue;
        write_cycle_head(j, &first, dc->cycle[c].name, cy->governing.sample);
        fprintf(f, "\"solved\": %zu, ", cy->solved);
        json_field(j, "time", cy->governing.time, "s", ", ");
        json_field(j, "p_max", cy->governing.result.p_max, "Pa", ", ");
        json_field(j, "q_max", cy->governing.result.q_max, "N", "}");
    }
    fprintf(f, "%s],\n", first ? "" : "\n        ");
    write_roller_case_json(j, p);
    write_roller_closed_json(j, p);
}

/* the slew drive's torque collective over the target life (sizing.h, computed in the sizing):
 * the levels in the ring's torque and in the tangential force per pinion, their hours */
static void write_gear_json(json_t *j, const sl_sizing_t *s)
{
    FILE *f = j->f;
    const sl_bearing_t *b = s->bearing;
    fprintf(f, "      \"gear\": {");
    json_field(j, "pitch_diameter", b->gear_diameter, "m", ", ");
    fprintf(f, "\"pinions\": %d, ", b->gear_pinions);
    json_field(j, "permissible_normal", b->gear_ft_normal, "N", ", ");
    json_field(j, "permissible_maximum", b->gear_ft_maximum, "N", ",\n        ");
    json_field(j, "drive_torque_max", s->torque_max, "N m", ", ");
    json_field(j, "tangential_force_max", s->gear_force_max, "N", ", ");
    json_field(j, "tangential_force_working", s->gear_force_working, "N", ",\n        ");
    json_quantity(j, "load_cycles_above_normal", s->gear_cycles_above_normal, 1.0, "1", 1, ", ");
    json_quantity(j, "time_above_normal", s->gear_hours_above_normal, 3600.0, "s", 0, ", ");
    json_quantity(j, "time_counted", s->gear_hours_total, 3600.0, "s", 0, ",\n        \"levels\": [");
    for (size_t l = 0; l < SL_GEAR_LEVELS; l++) {
        fprintf(f, "%s\n          {", l ? "," : "");
        json_field(j, "torque_from", s->gear_edge_torque[l], "N m", ", ");
        json_quantity(j, "torque_to", s->gear_edge_torque[l + 1], 1.0, "N m", 1, ", ");
        json_field(j, "force_from", s->gear_edge_force[l], "N", ", ");
        json_quantity(j, "force_to", s->gear_edge_force[l + 1], 1.0, "N", 1, ", ");
        json_quantity(j, "time", s->gear_hours[l], 3600.0, "s", 0, ", ");
        json_field(j, "time_share", s->gear_hours_total > 0.0 ? s->gear_hours[l] / s->gear_hours_total : 0.0, "1", "}");
    }
    fprintf(f, "\n        ]},\n");
}

/* the fixing bolts' VDI 2230 figures of a candidate (sizing.h: computed in the sizing) */
static void write_bolts_json(json_t *j, const sl_sizing_t *s, int k)
{
    FILE *f = j->f;
    const sl_bolt_joint_t *v = k ? &s->bearing->bolts2.vdi : &s->bearing->vdi;
    const sl_bolt_result_t *r = k ? &s->bolt2 : &s->bolt;
    if (k) /* the second circle (sizing.h), with its ring */
        fprintf(f, "      \"bolts_second\": {\"ring\": \"%s\", \"tightening_method\": ", s->bearing->bolts2.ring);
    else
        fprintf(f, "      \"bolts\": {\"tightening_method\": ");
    if (v->method[0])
        json_string(j, v->method);
    else
        fprintf(f, "null");
    fprintf(f, ", ");
    json_field(j, "alpha_A", v->tightening_factor, "1", ", ");
    json_field(j, "FM_zul", r->fm_zul, "N", ", ");
    json_field(j, "FM_min", r->fm_min, "N", ",\n        ");
    json_field(j, "MA", r->tightening_torque, "N m", ", ");
    json_field(j, "Phi", r->phi_stress, "1", ", ");
    fprintf(f, "\"Phi_basis\": \"%s\", ", r->phi_from_compliance ? "compliances" :
            v->load_factor > 0.0 ? "given load factor" : "bounding default");
    json_field(j, "FZ", r->fz, "N", ",\n        ");
    json_field(j, "FA_max", k ? s->bolt2_fa_max : s->bolt_fa_max, "N", ", ");
    json_field(j, "FKR", r->fkr, "N", ", ");
    json_field(j, "surface_pressure", r->p_max, "Pa", ", ");
    json_field(j, "engagement_min", r->m_min, "m", ",\n        ");
    json_field(j, "Fr", k ? s->bolt2_fr : s->bolt_fr, "N", ", ");
    json_field(j, "turning_torque", k ? s->bolt2_torque : s->bolt_torque, "N m", ", ");
    json_field(j, "FQ", r->fq, "N", ", ");
    json_field(j, "FKQ_required", r->fkq_required, "N", "},\n");
}

/* the revolutions (oscillations) of a life: an infinite life (the ring does not turn: no
 * rolling) is an infinite count, never inf * 0 = NaN */
static double life_count(double hours, double per_hour)
{
    return isinf(hours) ? INFINITY : hours * per_hour;
}

static void write_candidate(json_t *j, const sl_dutycycle_t *dc, const sl_sizing_t *s, int last)
{
    FILE *f = j->f;
    const sl_bearing_t *b = s->bearing;
    fprintf(f, "    {\n      \"name\": ");
    json_string(j, b->name);
    fprintf(f, ",\n      \"type\": ");
    json_string(j, sl_bearing_type_name(b->type));
    fprintf(f, ",\n      ");
    json_field(j, "pitch_diameter", b->pitch_diameter, "m", ",\n      \"ratings\": {");
    json_field(j, "Ca", s->ratings.ca, "N", ", ");
    json_field(j, "C0a", s->ratings.c0a, "N", ", ");
    json_field(j, "Cu", s->ratings.cu, "N", "");
    fprintf(f, ", \"from_geometry\": %s, \"basis\": ", s->ratings.from_geometry ? "true" : "false");
    json_string(j, s->ratings.basis);
    fprintf(f, "},\n      ");
    json_quantity(j, "static_safety", s->static_safety, 1.0, "1", 1, ",\n      ");
    json_field(j, "equivalent_load", s->equivalent_load, "N", ",\n      ");
    json_quantity(j, "revolution_rate", s->revolutions_per_hour, 1.0 / 3600.0, "1/s", 0, ",\n      ");
    json_quantity(j, "oscillation_rate", s->oscillations_per_hour, 1.0 / 3600.0, "1/s", 0, ",\n      ");
    json_field(j, "mean_oscillation", s->mean_oscillation, "rad", ",\n      ");
    json_quantity(j, "L10_revolutions", life_count(s->l10_hours, s->revolutions_per_hour), 1.0, "1", 1, ",\n      ");
    json_quantity(j, "L10_oscillations", life_count(s->l10_hours, s->oscillations_per_hour), 1.0, "1", 1, ",\n      ");
    json_quantity(j, "L10_life", s->l10_hours, 3600.0, "s", 1, ",\n      ");
    json_quantity(j, "Lnm_life", s->lnm_hours, 3600.0, "s", 1, ",\n      ");
    json_field(j, "a1", s->a1, "1", ",\n      ");
    json_field(j, "a_iso", s->a_iso, "1", ",\n");
    static const char *const bases[] = {[SL_LIFE_RATING] = "rating", [SL_LIFE_SERVICE_CURVE] = "service-curve",
                                        [SL_LIFE_ISO281] = "iso281"};
    fprintf(f, "      \"life_basis\": {\"basis\": \"%s\", \"Lnm_label\": ", bases[dc->duty.life_basis]);
    json_string(j, s->rating_label);
    fprintf(f, ", \"verdict_label\": ");
    json_string(j, s->verdict_label);
    fprintf(f, ", \"a_iso_in_life\": %s},\n      \"smallest_static_safety\": ", s->a_iso_in_life ? "true" : "false");
    if (s->static_min_id[0]) {
        fprintf(f, "{");
        json_quantity(j, "safety", s->static_min, 1.0, "1", 1, ", ");
        json_field(j, "required", s->static_min_required, "1", ", \"check\": ");
        json_string(j, s->static_min_id);
        fprintf(f, ", \"name\": ");
        json_string(j, s->static_min_name);
        fprintf(f, "},\n");
    } else {
        fprintf(f, "null,\n");
    }
    if (s->has_turning_torque) {
        fprintf(f, "      ");
        json_field(j, "turning_torque_max", s->torque_max, "N m", ",\n");
    }
    if (s->lube.present)
        write_lubrication_json(j, &s->lube);
    if (s->raceway)
        write_raceway_json(j, dc, s);
    if (s->roller)
        write_roller_json(j, dc, s);
    if (s->has_gear_collective)
        write_gear_json(j, s);
    if (s->has_bolt_result)
        write_bolts_json(j, s, 0);
    if (s->has_bolt2_result)
        write_bolts_json(j, s, 1);
    fprintf(f, "      \"pass\": %s,\n      \"not_verified\": %zu,\n      \"checks\": [\n", s->pass ? "true" : "false",
            s->n_not_verified);
    for (size_t c = 0; c < s->n_checks; c++)
        write_check(j, dc, &s->check[c], NULL, c + 1 == s->n_checks);
    fprintf(f, "      ],\n      \"notes\": [");
    for (size_t n = 0; n < s->n_notes; n++) {
        fprintf(f, "%s\n        ", n ? "," : "");
        json_string(j, s->note[n]);
    }
    fprintf(f, "%s]\n    }%s\n", s->n_notes ? "\n      " : "", last ? "" : ",");
}

/* a use of the duty: a working cycle or a load spectrum by name, the other null */
static void write_use(json_t *j, const sl_dutycycle_t *dc, const sl_use_t *use, int last)
{
    int spectrum = use->cycle == (size_t)-1;
    fprintf(j->f, "\n      {\"cycle\": ");
    if (spectrum) fprintf(j->f, "null");
    else json_string(j, dc->cycle[use->cycle].name);
    fprintf(j->f, ", \"spectrum\": ");
    if (spectrum) json_string(j, dc->spectrum[use->spectrum].name);
    else fprintf(j->f, "null");
    fprintf(j->f, ", ");
    json_field(j, "share", use->share, "1", ", ");
    /* cycles per hour to 1/s; none for a spectrum (its rows give revolutions) */
    json_quantity(j, "cycle_rate", spectrum ? INFINITY : use->cycles_per_hour, 1.0 / 3600.0, "1/s", 1,
                  last ? "}\n    " : "},");
}

/* a measured cycle (measured.h): "measured": {"file", "format", "sha256", "not_measured"} */
static int measured_signal(const sl_measured_t *ms, size_t n_joints, size_t s)
{
    char name[32];
    sl_signal_name(sl_signals_at(n_joints, s), name, sizeof name);
    return sl_measured_has_signal(ms, name);
}

static void write_measured(json_t *j, const sl_measured_t *ms)
{
    char sha[65];
    sl_sha256_hex(ms->sha256, sha);
    fprintf(j->f, "\"measured\": {\"file\": ");
    json_string(j, ms->file);
    fprintf(j->f, ", \"format\": \"%s\", \"sha256\": \"%s\", \"not_measured\": [",
            sl_measured_format_name(ms->format), sha);
    size_t nj = ms->n_joints, n = 0;
    for (size_t s = sl_signals_first_load(nj); s < sl_signals_count(nj); s++)
        if (!measured_signal(ms, nj, s)) {
            char name[32];
            sl_signal_name(sl_signals_at(nj, s), name, sizeof name);
            fprintf(j->f, "%s\"%s\"", n++ ? ", " : "", name);
        }
    fprintf(j->f, "]},\n      ");
}

/* the title block of the case (<document>), or null; a date not given is the report's own */
static void write_document(json_t *j, const sl_dutycycle_t *dc, time_t report_date)
{
    FILE *f = j->f;
    fprintf(f, "  \"document\": ");
    if (!dc->has_document) {
        fprintf(f, "null,\n");
        return;
    }
    const sl_document_t *doc = &dc->document;
    char date[16];
    snprintf(date, sizeof date, "%s", doc->date);
    if (!date[0]) {
        struct tm tm;
        gmtime_r(&report_date, &tm);
        strftime(date, sizeof date, "%Y-%m-%d", &tm);
    }
    const char *key[] = {"project", "number", "revision", "prepared", "checked", "approved", "date"};
    const char *val[] = {doc->project, doc->number, doc->revision, doc->prepared, doc->checked, doc->approved,
                         date};
    fprintf(f, "{");
    for (size_t k = 0; k < sizeof key / sizeof key[0]; k++) {
        fprintf(f, "%s\"%s\": ", k ? ", " : "", key[k]);
        json_string(j, val[k]);
    }
    fprintf(f, "},\n");
}

/* a cylinder's peak: null when no cycle had joint motion (not known, hydraulics.h), else finite */
static void json_peak(json_t *j, const sl_hydraulics_t *h, const char *key, double v, const char *unit,
                      const char *after)
{
    if (h->seen)
        json_field(j, key, v, unit, after);
    else
        fprintf(j->f, "\"%s\": {\"value\": null, \"unit\": \"%s\"}%s", key, unit, after);
}

/* the cylinders' peaks and checks (hydraulics.h), only when the case has cylinders */
static void write_cylinders(json_t *j, const sl_report_t *run)
{
    const sl_hydraulics_t *h = run->hydraulics;
    const sl_dutycycle_t *dc = run->dutycycle;
    if (!h)
        return;
    fprintf(j->f, "  \"cylinders\": [\n");
    for (size_t k = 0; k < h->n_cylinders; k++) {
        const sl_cylinder_t *cy = &dc->cylinder[k];
        fprintf(j->f, "    {\"name\": ");
        json_string(j, cy->name);
        fprintf(j->f, ", \"body\": ");
        json_string(j, dc->machine.body[cy->body].name);
        fprintf(j->f, ", \"count\": %u, ", cy->count);
        json_field(j, "bore", cy->bore, "m", ", ");
        json_field(j, "rod", cy->rod, "m", ", ");
        json_field(j, "relief_pressure", cy->relief_pressure, "Pa", ",\n     ");
        json_peak(j, h, "force_max", h->force_max[k].value, "N", ", ");
        json_peak(j, h, "force_min", h->force_min[k].value, "N", ", ");
        json_peak(j, h, "piston_pressure_max", h->p_piston[k].value, "Pa", ", ");
        json_peak(j, h, "rod_pressure_max", h->p_rod[k].value, "Pa", ",\n     ");
        json_peak(j, h, "length_min", h->length_min[k].value, "m", ", ");
        json_peak(j, h, "length_max", h->length_max[k].value, "m", ", ");
        fprintf(j->f, "\"samples_beyond_stroke\": %zu}%s\n", h->beyond_stroke[k], k + 1 == h->n_cylinders ? "" : ",");
    }
    fprintf(j->f, "  ],\n  \"cylinder_checks\": [\n");
    for (size_t k = 0; k < h->n_checks; k++)
        write_check(j, dc, &h->check[k], NULL, k + 1 == h->n_checks);
    fprintf(j->f, "  ],\n");
}

static void write_sizing(json_t *j, const sl_report_t *run)
{
    FILE *f = j->f;
    write_structure(j, run);
    write_cylinders(j, run);
    fprintf(f, "  \"verdict\": \"%s\",\n", run->verdict); /* the analysis' (sl_run_verdict_name) */
    if (run->n_sizing == 0)
        return;
    const sl_dutycycle_t *dc = run->dutycycle;
    fprintf(f, "  \"chosen_bearing\": ");
    if (run->chosen >= 0)
        json_string(j, run->sizing[run->chosen].bearing->name);
    else
        fprintf(f, "null");
    fprintf(f, ",\n  \"duty\": {");
    json_quantity(j, "operating_time_per_year", dc->duty.hours_per_year, 3600.0, "s", 0, ", ");
    json_quantity(j, "target_life", dc->duty.target_hours, 3600.0, "s", 0, ", ");
    json_field(j, "reliability", dc->duty.reliability, "1", ", ");
    json_field(j, "application_factor", dc->duty.application_factor, "1", ",\n    \"uses\": [");
    for (size_t u = 0; u < dc->duty.n_uses; u++)
        write_use(j, dc, &dc->duty.use[u], u + 1 == dc->duty.n_uses);
    fprintf(f, "]},\n");
    fprintf(f, "  \"candidates\": [\n");
    for (size_t k = 0; k < run->n_sizing; k++)
        write_candidate(j, dc, &run->sizing[k], k + 1 == run->n_sizing);
    fprintf(f, "  ],\n");
}

/* the files of the run: every output of the set, this file the last */
static void write_outputs(json_t *j, const sl_report_t *run)
{
    size_t n = sl_outset_count(run->outputs);
    fprintf(j->f, "  \"outputs\": [");
    for (size_t k = 0; k < n; k++) {
        fprintf(j->f, "\n    ");
        json_string(j, sl_outset_path(run->outputs, k));
        fprintf(j->f, "%s", k + 1 < n ? "," : "");
    }
    fprintf(j->f, "\n  ],\n");
}


/* the load collective for the bearing maker (collective.h); an unknown speed or share
 * (a spectrum row given by revolutions) is null */
static void write_collective_json(json_t *j, const sl_collective_t *c)
{
    if (!c)
        return;
    FILE *f = j->f;
    fprintf(f, "  \"load_collective\": [");
    for (size_t k = 0; k < c->n; k++) {
        const sl_collective_level_t *l = &c->level[k];
        fprintf(f, "%s\n    {\"source\": ", k ? "," : "");
        json_string(j, l->source);
        fprintf(f, ", ");
        /* the idle level's loads are not known: null */
        json_quantity(j, "m_from", isnan(l->m_from) ? INFINITY : l->m_from, 1.0, "N m", 1, ", ");
        json_quantity(j, "m_to", isnan(l->m_to) ? INFINITY : l->m_to, 1.0, "N m", 1, ", ");
        json_quantity(j, "fa", isnan(l->fa) ? INFINITY : l->fa, 1.0, "N", 1, ", ");
        json_quantity(j, "fr", isnan(l->fr) ? INFINITY : l->fr, 1.0, "N", 1, ", ");
        json_quantity(j, "m", isnan(l->m) ? INFINITY : l->m, 1.0, "N m", 1, ", ");
        json_quantity(j, "m_max", isnan(l->m_max) ? INFINITY : l->m_max, 1.0, "N m", 1, ", ");
        json_quantity(j, "fstat", isnan(l->fstat) ? INFINITY : l->fstat, 1.0, "1", 1, ", ");
        json_quantity(j, "speed", isnan(l->speed) ? INFINITY : l->speed, 1.0 / 60.0, "1/s", 1, ", ");
        json_quantity(j, "time_share", isnan(l->time_share) ? INFINITY : l->time_share, 1.0, "1", 1, ", ");
        json_quantity(j, "revolution_rate", l->revolutions_per_hour, 1.0 / 3600.0, "1/s", 0, "}");
    }
    fprintf(f, "%s],\n", c->n ? "\n  " : "");
}

int sl_results_write_json(const sl_report_t *run, const char *path, sl_diag_t *diag)
{
    const sl_dutycycle_t *dc = run->dutycycle;
    sl_output_t out;
    int st = sl_output_open(&out, run->outputs, path, diag);
    if (st != SL_OK)
        return st;
    json_t json = {.f = out.fp}, *j = &json;
    FILE *f = out.fp;
    char sha[65];
    sl_sha256_hex(dc->sha256, sha);
    fprintf(f, "{\n  \"schema_version\": %d,\n  \"tool\": \"slewlife\",\n  \"tool_version\": ",
            SL_RESULTS_SCHEMA_VERSION);
    json_string(j, run->version);
    fprintf(f, ",\n  \"case\": ");
    json_string(j, dc->name);
    fprintf(f, ",\n  \"input\": ");
    json_string(j, run->input_name);
    fprintf(f, ",\n  \"input_sha256\": \"%s\",\n", sha);
    write_document(j, dc, run->date);
    size_t n_measured = 0; /* the report's document control says the same (report.c) */
    for (size_t c = 0; c < dc->n_cycles; c++)
        n_measured += dc->measured && dc->measured[c].present ? 1 : 0;
    if (n_measured && n_measured == dc->n_cycles)
        fprintf(f, "  \"method\": \"ring load measured (every cycle read from its file), no model of the machine\",\n");
    else if (n_measured)
        fprintf(f, "  \"method\": \"ring load by Kane's equations with undetermined multipliers "
                   "(Salinic et al., eqs. 1-14), generalised to N bodies and 3-D; %zu of %zu cycles measured\",\n",
                n_measured, dc->n_cycles);
    else
        fprintf(f, "  \"method\": \"ring load by Kane's equations with undetermined multipliers "
                   "(Salinic et al., eqs. 1-14), generalised to N bodies and 3-D\",\n");
    fprintf(f, "  \"cycles\": [\n");
    for (size_t c = 0; c < dc->n_cycles; c++) {
        const sl_cycle_result_t *h = &run->cycle[c];
        fprintf(f, "    {\n      \"name\": ");
        json_string(j, dc->cycle[c].name);
        fprintf(f, ",\n      \"samples\": %zu,\n      ", h->n);
        const sl_measured_t *ms = dc->measured && dc->measured[c].present ? &dc->measured[c] : NULL;
        if (ms)
            write_measured(j, ms);
        json_field(j, "duration", h->peak[0].max - h->peak[0].min, "s", ",\n      \"extremes\": {\n");
        size_t last = h->n_signals - 1;
        for (size_t s = sl_signals_first_load(h->n_joints); ms && s < h->n_signals; s++)
            if (measured_signal(ms, h->n_joints, s))
                last = s;
        for (size_t s = sl_signals_first_load(h->n_joints); s < h->n_signals; s++) {
            sl_signal_t sig = sl_signals_at(h->n_joints, s);
            char name[32];
            sl_signal_name(sig, name, sizeof name);
            if (ms && !measured_signal(ms, h->n_joints, s))
                continue; /* not measured (FW, joint forces not in the file): in "not_measured" */
            json_extremes(j, name, sl_signal_unit(sig), &h->peak[s], s == last);
        }
        fprintf(f, "      }\n    }%s\n", c + 1 < dc->n_cycles ? "," : "");
    }
    fprintf(f, "  ],\n");
    write_collective_json(j, run->collective);
    write_sizing(j, run);
    write_outputs(j, run);
    fprintf(f, "  \"defaults\": [");
    for (size_t k = 0; k < dc->n_defaults; k++) {
        fprintf(f, "%s\n    ", k ? "," : "");
        json_string(j, dc->defaults[k]);
    }
    fprintf(f, "%s],\n  \"warnings\": [", dc->n_defaults ? "\n  " : "");
    for (size_t w = 0; w < dc->n_warnings; w++) {
        fprintf(f, "%s\n    ", w ? "," : "");
        json_string(j, dc->warning[w]);
    }
    fprintf(f, "%s]\n}\n", dc->n_warnings ? "\n  " : "");
    if (json.bad_key) {
        sl_output_abort(&out);
        return sl_diag_set(diag, SL_EINTERNAL, path, 0, "internal error: the result '%s' is not a finite number "
                           "(an input outside the range the checks know; please report it with the case)",
                           json.bad_key);
    }
    return sl_output_commit(&out, diag);
}

/* one JSON string at *p (p after its opening quote), unescaped into a malloc'ed text; *p is
 * left after the closing quote; NULL when it is malformed or uses an escape we never write */
static char *read_json_string(const char **p, const char *end)
{
    const char *s = *p, *q = s;
    while (q < end && *q != '"')
        q += *q == '\\' && q + 1 < end ? 2 : 1;
    size_t n = 0;
    char *out = malloc((size_t)(q - s) + 1);
    if (!out)
        return NULL;
    while (s < end && *s != '"') {
        if (*s == '\\') {
            if (s + 1 >= end || (s[1] != '"' && s[1] != '\\')) {
                free(out);
                return NULL;
            }
            s++;
        }
        out[n++] = *s++;
    }
    if (s >= end) {
        free(out);
        return NULL;
    }
    out[n] = '\0';
    *p = s + 1;
    return out;
}

int sl_results_previous_outputs(const char *path, char ***list, size_t *n, sl_diag_t *diag)
{
    *list = NULL;
    *n = 0;
    FILE *f = fopen(path, "rb");
    if (!f)
        return SL_OK;
    static const size_t limit = 16u << 20; /* a results file is far smaller */
    char *text = malloc(limit + 1);
    size_t len = text ? fread(text, 1, limit, f) : 0;
    fclose(f);
    if (!text)
        return sl_diag_set(diag, SL_ENOMEM, path, 0, "out of memory");
    text[len] = '\0';
    const char *key = "\"outputs\": [";
    const char *p = strstr(text, key), *end = text + len;
    int st = SL_OK;
    for (p = p ? p + strlen(key) : end; st == SL_OK && p < end && *p != ']'; p++) {
        if (*p != '"')
            continue;
        p++;
        char *name = read_json_string(&p, end);
        char **grown = name ? realloc(*list, (*n + 1) * sizeof **list) : NULL;
        if (!grown) {
            free(name);
            break; /* a list we cannot read whole is not used beyond what was read */
        }
        *list = grown;
        (*list)[(*n)++] = name;
        p--;
    }
    free(text);
    return st;
}

/* a CSV text field: quoted when it holds a comma, a quote or a line end */
static void csv_text(FILE *f, const char *s)
{
    if (!strpbrk(s, ",\"\n\r")) {
        fputs(s, f);
        return;
    }
    fputc('"', f);
    for (; *s; s++) {
        if (*s == '"')
            fputc('"', f);
        fputc(*s, f);
    }
    fputc('"', f);
}

/* ",number": the shortest round-trip text; a non-finite value is an empty field (none) */
static void csv_num(FILE *f, double v)
{
    fputc(',', f);
    sl_numfmt_put(f, v);
}

static void csv_check(FILE *f, const sl_dutycycle_t *dc, const char *owner, const sl_check_t *c)
{
    double scale;
    const char *unit = sl_results_check_unit(c, &scale);
    csv_text(f, owner);
    fprintf(f, ",%s,", c->id);
    csv_text(f, c->name);
    if (c->not_verified) /* empty figures: the check could not be made */
        fputs(",,", f);
    else {
        csv_num(f, c->value * scale);
        csv_num(f, c->limit * scale);
    }
    fputc(',', f);
    csv_text(f, unit);
    if (c->not_verified)
        fputc(',', f);
    else
        csv_num(f, c->utilisation);
    fprintf(f, ",%d,", c->pass);
    if (c->at_sample) {
        csv_text(f, dc->cycle[c->cycle].name);
        fputc(',', f);
        csv_text(f, dc->cycle[c->cycle].phase[c->phase].name);
        csv_num(f, c->time);
        fprintf(f, ",%zu,", c->sample);
    } else {
        fputs(",,,,", f);
    }
    csv_text(f, c->where);
    fputc(',', f);
    csv_text(f, c->basis);
    fputc('\n', f);
}

static int open_table(sl_output_t *out, const sl_report_t *run, const char *base, const char *suffix,
                      sl_diag_t *diag)
{
    char path[4200];
    snprintf(path, sizeof path, "%s-%s.csv", base, suffix);
    return sl_output_open(out, run->outputs, path, diag);
}

/* a table that was written whole is committed; else it is removed */
static int finish_table(sl_output_t *out, int st, sl_diag_t *diag)
{
    if (st != SL_OK) {
        sl_output_abort(out);
        return st;
    }
    return sl_output_commit(out, diag);
}

/* kappa, h_min and Lambda along every cycle of the duty, for the bearing the report shows: its
 * film trace (analysis.h).  One row per bucket of the trace: with one sample per bucket
 * (cycles of up to SL_TRACE_BUCKETS samples, every shipped case) the samples themselves; in a
 * longer cycle, each bucket's smallest kappa, h_min and Lambda, at the time of its smallest
 * h_min (the conservative figures). */
static int write_lubrication(const sl_report_t *run, const char *base, sl_diag_t *diag)
{
    const sl_dutycycle_t *dc = run->dutycycle;
    const sl_sizing_t *s = &run->sizing[run->shown];
    sl_output_t out;
    int st = open_table(&out, run, base, "lubrication", diag);
    if (st != SL_OK)
        return st;
    fprintf(out.fp, "cycle,bearing,t_s,kappa,h_min_m,Lambda\n");
    for (size_t c = 0; c < dc->n_cycles && st == SL_OK; c++) {
        const sl_trace_t *tr = &s->cycle[c].film;
        for (size_t k = 0; tr->b && k < tr->used; k++) {
            const sl_bucket_t *b[SL_FILM_COLUMNS];
            for (size_t col = 0; col < SL_FILM_COLUMNS; col++)
                b[col] = &tr->b[col * tr->n_buckets + k];
            csv_text(out.fp, dc->cycle[c].name);
            fputc(',', out.fp);
            csv_text(out.fp, s->bearing->name);
            csv_num(out.fp, b[SL_FILM_H_MIN]->t_lo);
            csv_num(out.fp, b[SL_FILM_KAPPA]->lo);
            csv_num(out.fp, b[SL_FILM_H_MIN]->lo);
            csv_num(out.fp, b[SL_FILM_LAMBDA]->lo);
            fputc('\n', out.fp);
        }
    }
    return finish_table(&out, st, diag);
}

/* the load spectra of the report: rainflow range-mean matrix of M, 20 x 20 bins over the
 * signal's span (the report's grid), one working cycle with its residue repeated, every
 * cycle of the duty */
static int write_spectrum(const sl_report_t *run, const char *base, sl_diag_t *diag)
{
    const sl_dutycycle_t *dc = run->dutycycle;
    sl_output_t out;
    int st = open_table(&out, run, base, "spectrum", diag);
    if (st != SL_OK)
        return st;
    fprintf(out.fp, "cycle,signal,range_lo_Nm,range_hi_Nm,mean_lo_Nm,mean_hi_Nm,cycles\n");
    for (size_t c = 0; c < dc->n_cycles && st == SL_OK; c++) {
        const sl_cycle_result_t *h = &run->cycle[c];
        double lo = h->spectrum_lo, hi = h->spectrum_hi;
        const sl_rainflow_matrix_t *m = sl_rainflow_range_mean(h->spectrum);
        double rw = (hi - lo) / 20.0;
        for (size_t r = 0; r < 20; r++)
            for (size_t k = 0; k < 20; k++)
                if (m->count[r * 20 + k] > 0.0) {
                    csv_text(out.fp, dc->cycle[c].name);
                    fputs(",M", out.fp);
                    csv_num(out.fp, r * rw);
                    csv_num(out.fp, (r + 1) * rw);
                    csv_num(out.fp, lo + k * rw);
                    csv_num(out.fp, lo + (k + 1) * rw);
                    csv_num(out.fp, m->count[r * 20 + k]);
                    fputc('\n', out.fp);
                }
    }
    return finish_table(&out, st, diag);
}

/* the duty's load collective for the bearing maker (collective.h): levels of M, then the
 * spectra's rows; an unknown speed or share (a row given by revolutions) is an empty field */
static int write_collective(const sl_report_t *run, const char *base, sl_diag_t *diag)
{
    const sl_collective_t *c = run->collective;
    sl_output_t out;
    int st = open_table(&out, run, base, "collective", diag);
    if (st != SL_OK)
        return st;
    fprintf(out.fp, "source,M_from_Nm,M_to_Nm,Fa_N,Fr_N,M_Nm,M_max_Nm,speed_1_s,time_share,revolution_rate_1_s,fstat\n");
    for (size_t k = 0; k < c->n; k++) {
        const sl_collective_level_t *l = &c->level[k];
        csv_text(out.fp, l->source);
        csv_num(out.fp, l->m_from);
        csv_num(out.fp, l->m_to);
        csv_num(out.fp, l->fa);
        csv_num(out.fp, l->fr);
        csv_num(out.fp, l->m);
        csv_num(out.fp, l->m_max);
        csv_num(out.fp, l->speed / 60.0);                   /* r/min to 1/s */
        csv_num(out.fp, l->time_share);
        csv_num(out.fp, l->revolutions_per_hour / 3600.0);  /* per operating second */
        csv_num(out.fp, l->fstat);                          /* a load case's; empty for the others */
        fputc('\n', out.fp);
    }
    return finish_table(&out, st, diag);
}

/* the curves of the lubrication page: nu(T), and a_ISO against kappa for four x; the units
 * of x and y are columns of their own, as they differ from curve to curve */
/* the slew drive's torque collective of every candidate with a gear (sizing.h): per level the
 * ring's torque and the tangential force per pinion, the hours over the target life */
static int write_torque(const sl_report_t *run, const char *base, sl_diag_t *diag)
{
    sl_output_t out;
    int st = open_table(&out, run, base, "torque", diag);
    if (st != SL_OK)
        return st;
    fprintf(out.fp, "bearing,level,torque_from_Nm,torque_to_Nm,Ft_from_N,Ft_to_N,time_s,time_share,above_normal\n");
    for (size_t k = 0; k < run->n_sizing; k++) {
        const sl_sizing_t *s = &run->sizing[k];
        for (size_t l = 0; s->has_gear_collective && l < SL_GEAR_LEVELS; l++) {
            csv_text(out.fp, s->bearing->name);
            fprintf(out.fp, ",%zu", l + 1);
            csv_num(out.fp, s->gear_edge_torque[l]);
            csv_num(out.fp, s->gear_edge_torque[l + 1]);
            csv_num(out.fp, s->gear_edge_force[l]);
            csv_num(out.fp, s->gear_edge_force[l + 1]);
            csv_num(out.fp, s->gear_hours[l] * 3600.0);
            csv_num(out.fp, s->gear_hours_total > 0.0 ? s->gear_hours[l] / s->gear_hours_total : 0.0);
            fprintf(out.fp, ",%d\n", l >= SL_GEAR_LEVEL_NORMAL);
        }
    }
    return finish_table(&out, st, diag);
}

static int write_lubrication_curves(const sl_report_t *run, const char *base, sl_diag_t *diag)
{
    const sl_lube_sizing_t *lu = &run->sizing[run->shown].lube;
    sl_output_t out;
    int st = open_table(&out, run, base, "lubrication-curves", diag);
    if (st != SL_OK)
        return st;
    fprintf(out.fp, "curve,x,x_unit,y,y_unit\n");
    for (int k = 0; k < SL_LUBE_CURVE_T; k++) {
        fputs("nu_at_T", out.fp);
        csv_num(out.fp, lu->curve_t[k]);
        fputs(",degC", out.fp);
        csv_num(out.fp, lu->curve_nu[k] * 1e-6); /* mm^2/s to m^2/s */
        fputs(",m^2/s\n", out.fp);
    }
    for (int j = 0; j < SL_LUBE_CURVE_X; j++)
        for (int i = 0; i < SL_LUBE_CURVE_KAPPA; i++) {
            fprintf(out.fp, "a_iso_at_kappa_x%g", lu->curve_x[j]);
            csv_num(out.fp, lu->curve_kappa[i]);
            fputs(",1", out.fp);
            csv_num(out.fp, lu->curve_a_iso[j][i]);
            fputs(",1\n", out.fp);
        }
    return sl_output_commit(&out, diag);
}

int sl_results_write_tables(const sl_report_t *run, const char *base, sl_diag_t *diag)
{
    const sl_dutycycle_t *dc = run->dutycycle;
    sl_output_t out;
    int st = open_table(&out, run, base, "peaks", diag);
    if (st != SL_OK)
        return st;
    fprintf(out.fp, "cycle,signal,unit,min,t_min_s,max,t_max_s\n");
    for (size_t c = 0; c < dc->n_cycles; c++) {
        const sl_cycle_result_t *h = &run->cycle[c];
        for (size_t k = sl_signals_first_load(h->n_joints); k < h->n_signals; k++) {
            sl_signal_t sig = sl_signals_at(h->n_joints, k);
            char name[32];
            sl_signal_name(sig, name, sizeof name);
            if (dc->measured && dc->measured[c].present && !sl_measured_has_signal(&dc->measured[c], name))
                continue; /* not measured: no peak (the JSON's not_measured lists it) */
            const sl_peak_t *p = &h->peak[k];
            csv_text(out.fp, dc->cycle[c].name);
            fprintf(out.fp, ",%s,%s", name, sl_signal_unit(sig));
            csv_num(out.fp, p->min);
            csv_num(out.fp, p->t_min);
            csv_num(out.fp, p->max);
            csv_num(out.fp, p->t_max);
            fputc('\n', out.fp);
        }
    }
    if ((st = sl_output_commit(&out, diag)) != SL_OK || (st = write_spectrum(run, base, diag)) != SL_OK)
        return st;
    if (run->collective && run->collective->n > 0 && (st = write_collective(run, base, diag)) != SL_OK)
        return st;
    if (run->n_sizing == 0 && !run->structure)
        return SL_OK;
    if ((st = open_table(&out, run, base, "checks", diag)) != SL_OK)
        return st;
    fprintf(out.fp, "owner,id,check,value,limit,unit,utilisation,pass,cycle,phase,t_s,sample,where,basis\n");
    for (size_t k = 0; k < run->n_sizing; k++)
        for (size_t c = 0; c < run->sizing[k].n_checks; c++)
            csv_check(out.fp, dc, run->sizing[k].bearing->name, &run->sizing[k].check[c]);
    for (size_t c = 0; run->structure && c < run->structure->n_checks; c++)
        csv_check(out.fp, dc, "structure", &run->structure->check[c]);
    if ((st = sl_output_commit(&out, diag)) != SL_OK || run->n_sizing == 0)
        return st;
    if (dc->has_lubricant && ((st = write_lubrication(run, base, diag)) != SL_OK ||
                              (st = write_lubrication_curves(run, base, diag)) != SL_OK))
        return st;
    int gear = 0;
    for (size_t k = 0; k < run->n_sizing; k++)
        gear |= run->sizing[k].has_gear_collective;
    if (gear && (st = write_torque(run, base, diag)) != SL_OK)
        return st;
    if ((st = open_table(&out, run, base, "candidates", diag)) != SL_OK)
        return st;
    fprintf(out.fp, "bearing,type,pitch_diameter_m,Ca_N,C0a_N,Cu_N,from_geometry,static_safety,"
                    "equivalent_load_N,revolution_rate_1_s,L10_life_s,Lnm_life_s,a1,a_iso,pass,chosen\n");
    for (size_t k = 0; k < run->n_sizing; k++) {
        const sl_sizing_t *s = &run->sizing[k];
        csv_text(out.fp, s->bearing->name);
        fputc(',', out.fp);
        csv_text(out.fp, sl_bearing_type_name(s->bearing->type));
        csv_num(out.fp, s->bearing->pitch_diameter);
        csv_num(out.fp, s->ratings.ca);
        csv_num(out.fp, s->ratings.c0a);
        csv_num(out.fp, s->ratings.cu);
        fprintf(out.fp, ",%d", s->ratings.from_geometry);
        csv_num(out.fp, s->static_safety);
        csv_num(out.fp, s->equivalent_load);
        csv_num(out.fp, s->revolutions_per_hour / 3600.0);
        csv_num(out.fp, s->l10_hours * 3600.0);
        csv_num(out.fp, s->lnm_hours * 3600.0);
        csv_num(out.fp, s->a1);
        csv_num(out.fp, s->a_iso);
        fprintf(out.fp, ",%d,%d\n", s->pass, (int)k == run->chosen);
    }
    return sl_output_commit(&out, diag);
}
