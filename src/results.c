/* results.c — the JSON results file.  Keys are an interface: change them only together
 * with SL_RESULTS_SCHEMA_VERSION.  Numbers are written with %.17g (C locale). */
#include "results.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fatigue.h"
#include "lubrication.h"
#include "output.h"
#include "sha256.h"

static void json_string(FILE *f, const char *s)
{
    fputc('"', f);
    for (; *s; s++) {
        unsigned char c = (unsigned char)*s;
        if (c == '"' || c == '\\') fprintf(f, "\\%c", c);
        else if (c < 0x20) fprintf(f, "\\u%04x", c);
        else fputc(c, f);
    }
    fputc('"', f);
}

static void json_extremes(FILE *f, const char *name, const double *v, const double *t, size_t n, int last)
{
    size_t imin, imax;
    sl_ringload_extremes(v, n, &imin, &imax);
    fprintf(f, "        \"%s\": {\"min\": %.17g, \"t_min\": %.17g, \"max\": %.17g, \"t_max\": %.17g}%s\n",
            name, v[imin], t[imin], v[imax], t[imax], last ? "" : ",");
}

static void json_number(FILE *f, double v)
{
    if (isfinite(v))
        fprintf(f, "%.17g", v);
    else
        fprintf(f, "null"); /* JSON has no infinity: null means none (e.g. no rolling, no load) */
}

static void write_check(FILE *f, const sl_check_t *c, int last)
{
    fprintf(f, "          {\"name\": ");
    json_string(f, c->name);
    fprintf(f, ", \"value\": ");
    json_number(f, c->value);
    fprintf(f, ", \"limit\": ");
    json_number(f, c->limit);
    fprintf(f, ", \"unit\": ");
    json_string(f, c->unit);
    fprintf(f, ", \"utilisation\": ");
    json_number(f, c->utilisation);
    fprintf(f, ", \"pass\": %s, \"where\": ", c->pass ? "true" : "false");
    json_string(f, c->where);
    fprintf(f, ", \"basis\": ");
    json_string(f, c->basis);
    fprintf(f, "}%s\n", last ? "" : ",");
}

static void write_structure(FILE *f, const sl_report_t *run)
{
    fprintf(f, "  \"structure_checks\": [\n");
    for (size_t k = 0; run->structure && k < run->structure->n_checks; k++)
        write_check(f, &run->structure->check[k], k + 1 == run->structure->n_checks);
    fprintf(f, "  ],\n");
}

static void write_sizing(FILE *f, const sl_report_t *run)
{
    write_structure(f, run);
    if (run->n_sizing == 0) {
        fprintf(f, "  \"verdict\": \"%s\",\n", run->structure ? (run->structure->pass ? "pass" : "fail") : "not sized");
        return;
    }
    const sl_dutycycle_t *dc = run->dutycycle;
    int structure_ok = !run->structure || run->structure->pass;
    fprintf(f, "  \"verdict\": \"%s\",\n  \"chosen_bearing\": ", run->chosen >= 0 && structure_ok ? "pass" : "fail");
    if (run->chosen >= 0)
        json_string(f, run->sizing[run->chosen].bearing->name);
    else
        fprintf(f, "null");
    fprintf(f, ",\n  \"duty\": {\"hours_per_year\": %.17g, \"target_hours\": %.17g, \"reliability\": %.17g, "
               "\"application_factor\": %.17g},\n", dc->duty.hours_per_year, dc->duty.target_hours,
            dc->duty.reliability, dc->duty.application_factor);
    fprintf(f, "  \"candidates\": [\n");
    for (size_t k = 0; k < run->n_sizing; k++) {
        const sl_sizing_t *s = &run->sizing[k];
        const sl_bearing_t *b = s->bearing;
        fprintf(f, "    {\n      \"name\": ");
        json_string(f, b->name);
        fprintf(f, ",\n      \"type\": ");
        json_string(f, sl_bearing_type_name(b->type));
        fprintf(f, ",\n      \"pitch_diameter\": %.17g,\n      \"ratings\": {\"Ca\": %.17g, \"C0a\": %.17g, "
                   "\"Cu\": %.17g, \"from_geometry\": %s, \"basis\": ", b->pitch_diameter, s->ratings.ca,
                s->ratings.c0a, s->ratings.cu, s->ratings.from_geometry ? "true" : "false");
        json_string(f, s->ratings.basis);
        fprintf(f, "},\n      \"static_safety\": ");
        json_number(f, s->static_safety);
        fprintf(f, ",\n      \"equivalent_load\": %.17g,\n      \"revolutions_per_hour\": %.17g,\n"
                   "      \"oscillations_per_hour\": %.17g,\n      \"mean_oscillation_rad\": %.17g,\n"
                   "      \"L10_revolutions\": ", s->equivalent_load, s->revolutions_per_hour,
                s->oscillations_per_hour, s->mean_oscillation);
        json_number(f, s->l10_hours * s->revolutions_per_hour);
        fprintf(f, ",\n      \"L10_oscillations\": ");
        json_number(f, s->l10_hours * s->oscillations_per_hour);
        fprintf(f, ",\n      \"L10h\": ");
        json_number(f, s->l10_hours);
        fprintf(f, ",\n      \"Lnmh\": ");
        json_number(f, s->lnm_hours);
        fprintf(f, ",\n      \"a1\": %.17g,\n      \"a_iso\": %.17g,\n", s->a1, s->a_iso);
        if (s->lube.present) {
            const sl_lube_sizing_t *l = &s->lube;
            fprintf(f, "      \"lubrication\": {\"n_effective_rpm\": %.17g, \"nu\": %.17g, \"nu1\": ",
                    l->n_effective, l->nu);
            json_number(f, l->nu1);
            fprintf(f, ", \"kappa\": %.17g, \"regime\": ", l->kappa);
            json_string(f, sl_lube_regime(l->kappa));
            fprintf(f, ", \"e_C\": %.17g, \"x\": %.17g, \"a_iso_at_kappa\": %.17g, \"h_min\": ", l->ec, l->x,
                    l->a_iso_at_kappa);
            json_number(f, l->h_min);
            fprintf(f, ", \"lambda_min\": ");
            json_number(f, l->lambda_min);
            fprintf(f, ", \"grease_per_interval_m3\": %.17g, \"relubrication_hours\": %.17g, "
                       "\"relubrication_basis\": ", l->grease_per_interval, l->relubrication_hours);
            json_string(f, l->relubrication_basis);
            fprintf(f, "},\n");
        }
        fprintf(f, "      \"pass\": %s,\n      \"checks\": [\n", s->pass ? "true" : "false");
        for (size_t c = 0; c < s->n_checks; c++)
            write_check(f, &s->check[c], c + 1 == s->n_checks);
        fprintf(f, "      ],\n      \"notes\": [");
        for (size_t n = 0; n < s->n_notes; n++) {
            fprintf(f, "%s\n        ", n ? "," : "");
            json_string(f, s->note[n]);
        }
        fprintf(f, "%s]\n    }%s\n", s->n_notes ? "\n      " : "", k + 1 < run->n_sizing ? "," : "");
    }
    fprintf(f, "  ],\n");
}

int sl_results_write_json(const sl_report_t *run, const char *path, sl_diag_t *diag)
{
    const sl_dutycycle_t *dc = run->dutycycle;
    sl_output_t out;
    const char *inputs[] = {dc->path};
    int st = sl_output_open(&out, path, inputs, 1, diag);
    if (st != SL_OK)
        return st;
    FILE *f = out.fp;
    char sha[65];
    sl_sha256_hex(dc->sha256, sha);
    fprintf(f, "{\n  \"schema_version\": %d,\n  \"tool\": \"slewlife\",\n  \"tool_version\": ",
            SL_RESULTS_SCHEMA_VERSION);
    json_string(f, run->version);
    fprintf(f, ",\n  \"case\": ");
    json_string(f, dc->name);
    fprintf(f, ",\n  \"input\": ");
    json_string(f, run->input_name);
    fprintf(f, ",\n  \"input_sha256\": \"%s\",\n", sha);
    fprintf(f, "  \"units\": {\"force\": \"N\", \"moment\": \"N m\", \"time\": \"s\"},\n");
    fprintf(f, "  \"method\": \"ring load by Kane's equations with undetermined multipliers "
               "(Salinic et al., eqs. 1-14), generalised to N bodies and 3-D\",\n");
    fprintf(f, "  \"cycles\": [\n");
    for (size_t c = 0; c < dc->n_cycles; c++) {
        const sl_ringload_history_t *h = run->history[c];
        fprintf(f, "    {\n      \"name\": ");
        json_string(f, dc->cycle[c].name);
        fprintf(f, ",\n      \"samples\": %zu,\n      \"duration\": %.17g,\n      \"extremes\": {\n",
                h->n, h->t[h->n - 1] - h->t[0]);
        static const char *names[] = {"FW", "lambda1", "lambda2", "lambda3", "lambda4", "lambda5", "Fa", "Fr", "M"};
        for (size_t s = 0; s < 9; s++)
            json_extremes(f, names[s], sl_ringload_history_signal(h, names[s]), h->t, h->n, 0);
        for (size_t j = 0; j < h->n_joints; j++) {
            char name[32];
            snprintf(name, sizeof name, "Q%zu", j + 1);
            json_extremes(f, name, h->joint_force + j * h->n, h->t, h->n, j + 1 == h->n_joints);
        }
        fprintf(f, "      }\n    }%s\n", c + 1 < dc->n_cycles ? "," : "");
    }
    fprintf(f, "  ],\n");
    write_sizing(f, run);
    fprintf(f, "  \"defaults\": [");
    for (size_t k = 0; k < dc->n_defaults; k++) {
        fprintf(f, "%s\n    ", k ? "," : "");
        json_string(f, dc->defaults[k]);
    }
    fprintf(f, "%s],\n  \"warnings\": [", dc->n_defaults ? "\n  " : "");
    for (size_t w = 0; w < dc->n_warnings; w++) {
        fprintf(f, "%s\n    ", w ? "," : "");
        json_string(f, dc->warning[w]);
    }
    fprintf(f, "%s]\n}\n", dc->n_warnings ? "\n  " : "");
    return sl_output_commit(&out, diag);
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

static void csv_check(FILE *f, const char *owner, const sl_check_t *c)
{
    csv_text(f, owner);
    fputc(',', f);
    csv_text(f, c->name);
    fprintf(f, ",%.17g,%.17g,", c->value, c->limit);
    csv_text(f, c->unit);
    fprintf(f, ",%.17g,%d,", c->utilisation, c->pass);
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
    const char *inputs[] = {run->dutycycle->path};
    return sl_output_open(out, path, inputs, 1, diag);
}

/* kappa, h_min and Lambda along the first cycle of the duty, for the bearing the report shows */
static int write_lubrication(const sl_report_t *run, const char *base, sl_diag_t *diag)
{
    const sl_dutycycle_t *dc = run->dutycycle;
    const sl_sizing_t *s = &run->sizing[run->chosen >= 0 ? run->chosen : 0];
    size_t c = sl_dutycycle_main_cycle(dc);
    const sl_ringload_history_t *h = run->history[c];
    double *v = malloc(3 * h->n * sizeof *v);
    if (!v)
        return sl_diag_set(diag, SL_ENOMEM, base, 0, "out of memory");
    sl_sizing_film_history(dc, c, h, s->bearing, v, v + h->n, v + 2 * h->n);
    sl_output_t out;
    int st = open_table(&out, run, base, "lubrication", diag);
    if (st == SL_OK) {
        fprintf(out.fp, "t_s,kappa,h_min_m,Lambda\n");
        for (size_t k = 0; k < h->n; k++)
            fprintf(out.fp, "%.17g,%.17g,%.17g,%.17g\n", h->t[k], v[k], v[h->n + k], v[2 * h->n + k]);
        st = sl_output_commit(&out, diag);
    }
    free(v);
    return st;
}

/* the load spectrum of the report: rainflow range-mean matrix of M, 20 x 20 bins over the
 * signal's span (the report's grid), one working cycle with its residue repeated */
static int write_spectrum(const sl_report_t *run, const char *base, sl_diag_t *diag)
{
    const sl_dutycycle_t *dc = run->dutycycle;
    size_t c = sl_dutycycle_main_cycle(dc);
    const sl_ringload_history_t *h = run->history[c];
    double lo, hi;
    sl_rainflow_t *rf = sl_fatigue_spectrum(h->m, h->n, 20, &lo, &hi);
    if (!rf)
        return sl_diag_set(diag, SL_ENOMEM, base, 0, "out of memory");
    const sl_rainflow_matrix_t *m = sl_rainflow_range_mean(rf);
    sl_output_t out;
    int st = open_table(&out, run, base, "spectrum", diag);
    if (st == SL_OK) {
        fprintf(out.fp, "signal,range_lo_Nm,range_hi_Nm,mean_lo_Nm,mean_hi_Nm,cycles\n");
        double rw = (hi - lo) / 20.0;
        for (size_t r = 0; r < 20; r++)
            for (size_t k = 0; k < 20; k++)
                if (m->count[r * 20 + k] > 0.0)
                    fprintf(out.fp, "M,%.17g,%.17g,%.17g,%.17g,%.17g\n", r * rw, (r + 1) * rw, lo + k * rw,
                            lo + (k + 1) * rw, m->count[r * 20 + k]);
        st = sl_output_commit(&out, diag);
    }
    sl_rainflow_free(rf);
    return st;
}

/* the curves of the lubrication page: nu(T), and a_ISO against kappa for four x */
static int write_lubrication_curves(const sl_report_t *run, const char *base, sl_diag_t *diag)
{
    const sl_lubricant_t *l = &run->dutycycle->lubricant;
    const sl_sizing_t *s = &run->sizing[run->chosen >= 0 ? run->chosen : 0];
    int ball = sl_bearing_is_ball(s->bearing->type);
    sl_output_t out;
    int st = open_table(&out, run, base, "lubrication-curves", diag);
    if (st != SL_OK)
        return st;
    fprintf(out.fp, "curve,x,y\n");
    for (int k = 0; k <= 40; k++) {
        double t = 10.0 + 2.5 * k;
        fprintf(out.fp, "nu_mm2s_at_T_degC,%.17g,%.17g\n", t, sl_lube_viscosity(l, t));
    }
    static const double xs[4] = {0.01, 0.05, 0.2, 1.0};
    for (int j = 0; j < 4; j++)
        for (int i = 0; i < 80; i++) {
            double k = 0.1 + 3.9 * i / 79.0;
            fprintf(out.fp, "a_iso_at_kappa_x%g,%.17g,%.17g\n", xs[j], k, sl_lube_a_iso(ball, k, xs[j], l->a_iso_cap));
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
    static const char *names[] = {"FW", "lambda1", "lambda2", "lambda3", "lambda4", "lambda5", "Fa", "Fr", "M"};
    static const char *units[] = {"N", "N", "N", "N", "N m", "N m", "N", "N", "N m"};
    fprintf(out.fp, "cycle,signal,unit,min,t_min_s,max,t_max_s\n");
    for (size_t c = 0; c < dc->n_cycles; c++) {
        const sl_ringload_history_t *h = run->history[c];
        for (size_t k = 0; k < 9 + h->n_joints; k++) {
            char qname[32];
            const double *v;
            if (k < 9) {
                v = sl_ringload_history_signal(h, names[k]);
            } else {
                snprintf(qname, sizeof qname, "Q%zu", k - 8);
                v = h->joint_force + (k - 9) * h->n;
            }
            size_t imin, imax;
            sl_ringload_extremes(v, h->n, &imin, &imax);
            csv_text(out.fp, dc->cycle[c].name);
            fprintf(out.fp, ",%s,%s,%.17g,%.17g,%.17g,%.17g\n", k < 9 ? names[k] : qname, k < 9 ? units[k] : "N m",
                    v[imin], h->t[imin], v[imax], h->t[imax]);
        }
    }
    if ((st = sl_output_commit(&out, diag)) != SL_OK || (st = write_spectrum(run, base, diag)) != SL_OK)
        return st;
    if (run->n_sizing == 0 && !run->structure)
        return SL_OK;
    if ((st = open_table(&out, run, base, "checks", diag)) != SL_OK)
        return st;
    fprintf(out.fp, "owner,check,value,limit,unit,utilisation,pass,where,basis\n");
    for (size_t k = 0; k < run->n_sizing; k++)
        for (size_t c = 0; c < run->sizing[k].n_checks; c++)
            csv_check(out.fp, run->sizing[k].bearing->name, &run->sizing[k].check[c]);
    for (size_t c = 0; run->structure && c < run->structure->n_checks; c++)
        csv_check(out.fp, "structure", &run->structure->check[c]);
    if ((st = sl_output_commit(&out, diag)) != SL_OK || run->n_sizing == 0)
        return st;
    if (dc->has_lubricant && ((st = write_lubrication(run, base, diag)) != SL_OK ||
                              (st = write_lubrication_curves(run, base, diag)) != SL_OK))
        return st;
    if ((st = open_table(&out, run, base, "candidates", diag)) != SL_OK)
        return st;
    fprintf(out.fp, "bearing,type,pitch_diameter_m,Ca_N,C0a_N,Cu_N,from_geometry,static_safety,"
                    "equivalent_load_N,revolutions_per_h,L10h_h,Lnmh_h,a1,a_iso,pass,chosen\n");
    for (size_t k = 0; k < run->n_sizing; k++) {
        const sl_sizing_t *s = &run->sizing[k];
        csv_text(out.fp, s->bearing->name);
        fputc(',', out.fp);
        csv_text(out.fp, sl_bearing_type_name(s->bearing->type));
        fprintf(out.fp, ",%.17g,%.17g,%.17g,%.17g,%d,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%d,%d\n",
                s->bearing->pitch_diameter, s->ratings.ca, s->ratings.c0a, s->ratings.cu, s->ratings.from_geometry,
                s->static_safety, s->equivalent_load, s->revolutions_per_hour, s->l10_hours, s->lnm_hours, s->a1,
                s->a_iso, s->pass, (int)k == run->chosen);
    }
    return sl_output_commit(&out, diag);
}
