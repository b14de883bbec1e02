/* SPDX-License-Identifier: Apache-2.0 */
/* cli_distribution.c — `slewlife distribution CASE.xml [--bearing NAME] --load FA,FR,M`: the
 * raceway load distribution of one bearing of the case at one load point (raceway.h), as the
 * makers' online calculators give it: the most loaded element and its contact, the rings'
 * displacement, every element's loads and contact angles in both pairs, the safety against
 * the pressure limit, the case-core check, the ISO/TS 16281-style life at that load and NREL
 * DG03's closed-form Qmax beside it.  JSON on stdout or into FILE (written to a temporary
 * and renamed, output.h); a one-line summary on stderr. */
#include <getopt.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "base.h"
#include "bearing.h"
#include "cli.h"
#include "numparse.h"
#include "dutycycle.h"
#include "numfmt.h"
#include "output.h"
#include "raceway.h"
#include "roller.h"
#include "ring.h"

/* the options of slewlife distribution: what getopt_long parses, --help prints and slewlife(1) lists */
static const cli_option_t distribution_options[] = {
    {'l', 0, "load", "FA,FR,M", "axial force N (+ presses contact pair 1), radial force N,\n"
        "tilting moment N·m, signed"},
    {'b', 'b', "bearing", "NAME", "a bearing of the case or its catalogue that has a <raceway>\n"
        "(default: the first that has one)"},
    {'o', 'o', "output", "FILE.json", "the JSON (default and -: stdout)"},
    {0, 0, NULL, NULL, NULL}};

const cli_command_t cli_distribution_command = {
    "distribution", "[OPTIONS] CASE.xml --load FA,FR,M",
    "  The raceway load distribution of one bearing at one load point (rigid rings, exact\n"
    "  Hertz): the most loaded element, its contact angle, pressure and ellipse, the rings'\n"
    "  displacement, every element's loads, the safety against the pressure limit, the\n"
    "  case-core check, the life at that load (ISO/TS 16281 style) and DG03's Qmax; JSON.\n"
    "  With a <structure> in the <raceway>: the flexible rings' solution beside the rigid one\n"
    "  (ring.h), and the verdict from it (\"with this structure\"), the rings' deflection\n"
    "  against the maker's permissible value where given.\n"
    "  Exit 1 when the pressure limit is exceeded, an ellipse is truncated, the case is\n"
    "  too shallow or a ring's seat deflects more than permitted (the JSON is written all the same).\n",
    distribution_options, 28, 0};

typedef struct {
    const char *input, *output, *bearing, *load;
    cli_common_t common;
} dist_args_t;

/* FA,FR,M: exactly three plain finite decimals */
static int parse_load(const char *text, sl_raceway_load_t *load)
{
    double v[3];
    char field[64];
    const char *p = text;
    int k = 0;
    for (; k < 3; k++) {
        const char *comma = strchr(p, ',');
        size_t n = comma ? (size_t)(comma - p) : strlen(p);
        if (n >= sizeof field || (k < 2) != (comma != NULL))
            break;
        memcpy(field, p, n);
        field[n] = '\0';
        if (!sl_numparse_decimal(field, &v[k]))
            break;
        p = comma ? comma + 1 : p + n;
    }
    if (k < 3) {
        fprintf(stderr, "slewlife: error: distribution: --load %s: three finite decimal numbers FA,FR,M are needed "
                "(N, N, N·m, e.g. --load 250e3,20e3,400e3)\n", text);
        return 0;
    }
    memset(load, 0, sizeof *load);
    load->fa = v[0];
    load->fr = v[1];
    load->m = v[2];
    return 1;
}

/* 0: go on; -1: the help was printed; else the exit status */
static int parse_args(int argc, char **argv, dist_args_t *a, sl_raceway_load_t *load)
{
    cli_getopt_t g;
    cli_getopt_init(&g, &cli_distribution_command);
    memset(a, 0, sizeof *a);
    int c;
    optind = 1;
    opterr = 0;
    while ((c = getopt_long(argc, argv, g.shorts, g.longs, NULL)) != -1) {
        switch (c) {
        case 'l': a->load = optarg; break;
        case 'b': a->bearing = optarg; break;
        case 'o': a->output = optarg; break;
        case 'q': a->common.quiet = 1; break;
        case 'v': a->common.verbose = 1; break;
        case 'h': return cli_help(&cli_distribution_command) == 0 ? -1 : 3;
        default: return cli_option_error("distribution", c, argv);
        }
    }
    if (optind >= argc)
        return cli_usage_error("distribution", "%s", "distribution: CASE.xml is missing");
    if (optind + 1 < argc)
        return cli_usage_error("distribution", "distribution: one CASE.xml only, got also '%s'", argv[optind + 1]);
    a->input = argv[optind];
    if (!a->load)
        return cli_usage_error("distribution", "%s", "distribution: --load FA,FR,M is needed (N, N, N·m)");
    if (!parse_load(a->load, load))
        return 2;
    if (a->output && strcmp(a->output, "-") == 0)
        a->output = NULL; /* - is standard output, the default */
    return 0;
}

/* the bearing asked for, or the first with a raceway; NULL with the reason in diag */
static const sl_bearing_t *pick_bearing(const sl_dutycycle_t *dc, const char *name, sl_diag_t *diag)
{
    for (size_t k = 0; k < dc->n_bearings; k++) {
        const sl_bearing_t *b = &dc->bearing[k];
        if (name ? strcmp(b->name, name) != 0 : !b->has_raceway && !b->has_roller_raceway)
            continue;
        if (!b->has_raceway && !b->has_roller_raceway) {
            sl_diag_set(diag, SL_EINVAL, dc->path, 0, "distribution: bearing '%s' has no <raceway> (conformities, "
                        "clearance, ...): its load distribution needs one", b->name);
            return NULL;
        }
        return b;
    }
    if (name)
        sl_diag_set(diag, SL_EINVAL, dc->path, 0, "distribution: --bearing %s: no bearing of this name in the case "
                    "or its catalogue", name);
    else
        sl_diag_set(diag, SL_EINVAL, dc->path, 0, "distribution: no bearing of the case or its catalogue has a "
                    "<raceway>; its load distribution needs one");
    return NULL;
}

/* ---- JSON ------------------------------------------------------------------------------- */

static void put_key(FILE *f, int indent, const char *key)
{
    fprintf(f, "%*s\"%s\": ", indent, "", key);
}

/* a number, or null when it is not finite (an infinite life, a safety without load) */
static void put_num(FILE *f, double v)
{
    if (isfinite(v)) sl_numfmt_put(f, v);
    else fputs("null", f);
}

/* A quantity in the run's results form (results.c): {"value": number or null, "unit": "SI unit"},
 * coherent SI units without prefixes, "1" for a dimensionless figure; counts stay bare. */
static void put_quantity(FILE *f, double v, const char *unit)
{
    fputs("{\"value\": ", f);
    put_num(f, v);
    fprintf(f, ", \"unit\": \"%s\"}", unit);
}

static void field(FILE *f, int indent, const char *key, double v, const char *unit, int last)
{
    put_key(f, indent, key);
    put_quantity(f, v, unit);
    fputs(last ? "\n" : ",\n", f);
}

/* ", \"key\": {value, unit}" inside a one-line object */
static void inline_quantity(FILE *f, const char *key, double v, const char *unit)
{
    fprintf(f, ", \"%s\": ", key);
    put_quantity(f, v, unit);
}

static void field_bool(FILE *f, int indent, const char *key, int v, int last)
{
    put_key(f, indent, key);
    fprintf(f, "%s%s\n", v ? "true" : "false", last ? "" : ",");
}

/* a JSON string of a name (printable ASCII and UTF-8 as they are, quotes and controls escaped) */
static void put_string(FILE *f, const char *s)
{
    char utf8[SL_PATH_MAX * 3 + 4];
    sl_output_utf8(utf8, sizeof utf8, s);
    fputc('"', f);
    for (const unsigned char *p = (const unsigned char *)utf8; *p; p++) {
        if (*p == '"' || *p == '\\') fprintf(f, "\\%c", *p);
        else if (*p < 0x20) fprintf(f, "\\u%04x", *p);
        else fputc(*p, f);
    }
    fputc('"', f);
}

typedef struct {
    const sl_dutycycle_t *dc;
    const sl_bearing_t *b;
    const sl_raceway_model_t *m;
    sl_raceway_load_t load;
    sl_raceway_result_t r;
    sl_raceway_life_t life;
    int has_case;
    sl_raceway_case_t cs;
    double dg03;
    double ca;                      /* N, the Ca the contact ratings come from */
    double *q1, *q2, *a1, *a2;
    int flex;                       /* a <structure>: the flexible rings solved (ring.h) */
    sl_ring_result_t fr;
    sl_raceway_case_t fcs;          /* the case-core check at the flexible q_max */
    double *fq1, *fq2, *fw, *ff;    /* the flexible element loads, the rings' relative deflection, the
                                       balls' axial force on the rings */
    int fe_bolts[2];                /* ring k (inner 0, outer 1) is condensed: 1 its bolt block gave fe_force, 0 it has
                                       none (the bolts inside its matrix: the rigid formula) */
    int fe_count[2];                /* the bolt block's bolts */
    double fe_force[2], fe_psi[2];  /* its most loaded bolt's force (N) and angle (rad) */
} dist_t;

static const double DEG = 180.0 / SL_PI;

static void write_elements(FILE *f, const dist_t *d)
{
    const sl_raceway_model_t *m = d->m;
    int z = m->g.balls, n = m->rows * z;
    fputs("  \"elements\": [\n", f);
    for (int j = 0; j < n; j++) {
        double psi = m->g.first_ball_angle + 2.0 * SL_PI * (double)(j % z) / (double)z;
        psi = atan2(sin(psi), cos(psi)); /* (-180, 180] deg */
        fprintf(f, "    {\"row\": %d, \"index\": %d", j / z + 1, j % z);
        inline_quantity(f, "psi", psi, "rad");
        inline_quantity(f, "q1", d->q1[j], "N");
        inline_quantity(f, "q2", d->q2[j], "N");
        inline_quantity(f, "contact_angle1", d->a1[j], "rad");
        inline_quantity(f, "contact_angle2", d->a2[j], "rad");
        fprintf(f, "}%s\n", j + 1 < n ? "," : "");
    }
    fputs("  ]\n", f);
}

static void write_life(FILE *f, const dist_t *d)
{
    static const char *const ring[] = {"inner", "inner", "outer", "outer"};
    fputs("  \"life\": {\n", f);
    field(f, 4, "l10r_revolutions", d->life.l10r * 1e6, "1", 0); /* 10^6 revolutions to revolutions */
    field(f, 4, "ca", d->ca, "N", 0);
    char basis[512];
    snprintf(basis, sizeof basis, "ISO/TS 16281 style from the element loads, the contact ratings Qc from Ca %.4g kN "
             "(the closed form's, or the maker's): information. A run's verdict takes the closed-form rating life "
             "(Ca/P)^p, the makers' basis; the two differ by the loaded contact angles and the distribution only "
             "(pure axial: L10r / L10 = (sin a' / sin a)^3)", d->ca * 1e-3);
    put_key(f, 4, "basis");
    put_string(f, basis);
    fputs(",\n", f);
    fputs("    \"raceways\": [\n", f);
    int n = 4 * d->m->rows;
    for (int k = 0; k < n; k++) {
        fprintf(f, "      {\"row\": %d, \"ring\": \"%s\", \"pair\": %d", k / 4 + 1, ring[k % 4], k % 2 + 1);
        inline_quantity(f, "qc", d->life.qc[k], "N");
        inline_quantity(f, "qe", d->life.qe[k], "N");
        inline_quantity(f, "life_revolutions", d->life.life[k] * 1e6, "1"); /* 10^6 revolutions to revolutions */
        fprintf(f, "}%s\n", k + 1 < n ? "," : "");
    }
    fputs("    ]\n  },\n", f);
}

static void write_case(FILE *f, const dist_t *d)
{
    put_key(f, 2, "case_depth");
    if (!d->has_case) {
        fputs("null,\n", f);
        return;
    }
    fputs("{\n", f);
    field(f, 4, "required", d->cs.required_depth, "m", 0);
    field(f, 4, "given", d->m->g.case_depth > 0.0 ? d->cs.given_depth : NAN, "m", 0);
    field(f, 4, "tau_max", d->cs.tau_max, "Pa", 0);
    field(f, 4, "z_tau_max", d->cs.z_tau_max, "m", 0);
    field(f, 4, "tau_core", d->cs.tau_core, "Pa", 0);
    field_bool(f, 4, "ok", d->m->g.case_depth > 0.0 && d->cs.ok, 1);
    fputs("  },\n", f);
}

/* the deflection check: 1 pass, 0 fail, -1 not verified (no permissible value) */
static int deflection_verdict(const dist_t *d)
{
    double lim = d->b->structure.permissible_deflection;
    if (!(lim > 0.0)) return -1;
    return fmax(d->fr.deflection_max[0], d->fr.deflection_max[1]) <= lim;
}

/* a bolt circle on a condensed ring (level 2): its bolt block's most loaded bolt (compute_flexible) with
 * "source": the matrix's bolt block, or the rigid ring's formula where the matrix has none (its bolts inside
 * the matrix) or its block has another count than the circle */
static void write_condensed_bolts(FILE *f, const dist_t *d, const sl_bearing_bolts_t *c, int ring, int first)
{
    double rigid = sl_bearing_circle_bolt_force(c, d->load.fa, hypot(d->load.m, d->load.m_t));
    int fe = d->fe_bolts[ring] && d->fe_count[ring] == c->count;
    char source[200];
    if (fe)
        snprintf(source, sizeof source, "the condensed matrix's bolt block (%d bolts)", c->count);
    else if (d->fe_bolts[ring])
        snprintf(source, sizeof source, "rigid ring: 4 M / (n Db) - Fa / n (the matrix's bolt block has %d bolts, the "
                 "circle %d)", d->fe_count[ring], c->count);
    else
        snprintf(source, sizeof source, "rigid ring: 4 M / (n Db) - Fa / n (the condensed matrix has no bolt block: "
                 "its bolts are inside it)");
    fprintf(f, "%s\n      {\"ring\": \"%s\"", first ? "" : ",", c->ring);
    inline_quantity(f, "force", fe ? d->fe_force[ring] : rigid, "N");
    inline_quantity(f, "force_rigid", rigid, "N");
    if (fe) inline_quantity(f, "psi", d->fe_psi[ring], "rad");
    else fputs(", \"psi\": null", f);
    fputs(", \"source\": ", f);
    put_string(f, source);
    fputs("}", f);
}

/* the bolt circles on a level-1 ring: the most loaded bolt on the flexible ring at this load (ring.h
 * sl_ring_bolt_forces, the structure at psi = 0 of the load frame) beside the rigid ring's */
static void write_flexible_bolts(FILE *f, const dist_t *d)
{
    const sl_ring_structure_t *s = &d->b->structure;
    fputs("    \"bolts\": [", f);
    int first = 1;
    for (int k = 0; k < 2 && d->b->has_bolts; k++) {
        sl_bearing_bolts_t c;
        sl_bearing_bolts_of(d->b, k, &c);
        int ring = strcmp(c.ring, "inner") == 0 ? 0 : 1;
        double force, psi;
        if (c.present && s->condensed[ring][0]) {
            write_condensed_bolts(f, d, &c, ring, first);
            first = 0;
            continue;
        }
        if (!c.present || s->ring[ring].kind != SL_RING_BEAM || s->condensed[ring][0] ||
            sl_ring_bolt_forces(&s->ring[ring], d->m, 0.0, &d->load, d->ff, c.count, c.circle, 1440, NULL, &force,
                                &psi, NULL) != SL_OK)
            continue;
        fprintf(f, "%s\n      {\"ring\": \"%s\"", first ? "" : ",", c.ring);
        inline_quantity(f, "force", force, "N");
        inline_quantity(f, "force_rigid", sl_bearing_circle_bolt_force(&c, d->load.fa, hypot(d->load.m, d->load.m_t)), "N");
        inline_quantity(f, "psi", psi, "rad");
        fputs("}", f);
        first = 0;
    }
    fputs(first ? "],\n" : "\n    ],\n", f);
}

static void write_flexible(FILE *f, const dist_t *d)
{
    static const char *const verdict[] = {"not verified", "fail", "pass"};
    static const char *const kinds[] = {"rigid", "curved beam on its structure", "condensed matrix"};
    const sl_ring_result_t *r = &d->fr;
    const sl_ring_structure_t *s = &d->b->structure;
    int z = d->m->g.balls, n = d->m->rows * z;
    put_key(f, 2, "flexible");
    if (!d->flex) {
        fputs("null,\n", f);
        return;
    }
    char model[160];
    snprintf(model, sizeof model, "flexible rings (ring.h): inner %s, outer %s", kinds[s->ring[0].kind],
             kinds[s->ring[1].kind]);
    fputs("{\n", f);
    put_key(f, 4, "model");
    put_string(f, model);
    fputs(",\n", f);
    field(f, 4, "q_max", r->q_max, "N", 0);
    field(f, 4, "q_max_rigid", d->r.q_max, "N", 0);
    field(f, 4, "ratio", r->ratio, "1", 0);
    fprintf(f, "    \"q_max_pair\": %d,\n", r->q_max_pair);
    fprintf(f, "    \"q_max_row\": %d,\n", r->q_max_pair ? r->q_max_ball / z + 1 : 0);
    fprintf(f, "    \"q_max_index\": %d,\n", r->q_max_ball % z);
    field(f, 4, "q_max_psi", r->q_max_psi, "rad", 0);
    field(f, 4, "contact_angle", r->contact_angle, "rad", 0);
    field(f, 4, "p_max", r->p_max, "Pa", 0);
    field(f, 4, "safety_pressure", r->safety_pressure, "1", 0);
    field_bool(f, 4, "truncated", r->truncated, 0);
    field(f, 4, "truncation", r->truncation, "m", 0);
    put_key(f, 4, "case_depth_required");
    if (d->has_case) put_quantity(f, d->fcs.required_depth, "m");
    else fputs("null", f);
    fputs(",\n", f);
    field(f, 4, "deflection_inner", r->deflection_max[0], "m", 0);
    field(f, 4, "deflection_outer", r->deflection_max[1], "m", 0);
    field(f, 4, "permissible_deflection", s->permissible_deflection > 0.0 ? s->permissible_deflection : NAN, "m", 0);
    put_key(f, 4, "deflection_source");
    put_string(f, s->deflection_source);
    fputs(",\n", f);
    fprintf(f, "    \"structure_deflection\": \"%s\",\n", verdict[deflection_verdict(d) + 1]);
    fprintf(f, "    \"iterations\": %d,\n", r->iterations);
    field(f, 4, "residual", r->residual, "1", 0);
    write_flexible_bolts(f, d);
    fputs("    \"elements\": [\n", f);
    for (int j = 0; j < n; j++) {
        fprintf(f, "      {\"row\": %d, \"index\": %d", j / z + 1, j % z);
        inline_quantity(f, "q1", d->fq1[j], "N");
        inline_quantity(f, "q2", d->fq2[j], "N");
        inline_quantity(f, "deflection", d->fw[j % z], "m");
        inline_quantity(f, "axial_force", d->ff[j % z], "N");
        fprintf(f, "}%s\n", j + 1 < n ? "," : "");
    }
    fputs("    ]\n  },\n", f);
}

static void write_json(FILE *f, const dist_t *d)
{
    const sl_raceway_result_t *r = &d->r;
    fputs("{\n  \"schema_version\": 2,\n", f); /* 2: quantities as {value, unit} (standards/distribution.schema.json) */
    put_key(f, 2, "case");
    put_string(f, d->dc->path);
    fputs(",\n", f);
    put_key(f, 2, "bearing");
    put_string(f, d->b->name);
    fputs(",\n", f);
    fprintf(f, "  \"model\": \"rigid rings, exact Hertz point contact (complete elliptic integrals), %s\",\n",
            d->m->rows == 2 ? "eight-point (two four-point rows)" : "four-point");
    fputs("  \"load\": {\"fa\": ", f);
    put_quantity(f, d->load.fa, "N");
    inline_quantity(f, "fr", d->load.fr, "N");
    inline_quantity(f, "m", d->load.m, "N m");
    fputs("},\n", f);
    field(f, 2, "q_max", r->q_max, "N", 0);
    fprintf(f, "  \"q_max_pair\": %d,\n", r->q_max_pair);
    fprintf(f, "  \"q_max_row\": %d,\n", r->q_max_pair ? r->q_max_ball / d->m->g.balls + 1 : 0);
    fprintf(f, "  \"q_max_index\": %d,\n", r->q_max_ball % d->m->g.balls);
    field(f, 2, "q_max_psi", r->q_max_psi, "rad", 0);
    field(f, 2, "contact_angle", r->contact_angle, "rad", 0);
    field(f, 2, "p_max", r->p_max, "Pa", 0);
    fprintf(f, "  \"p_max_ring\": \"%s\",\n", r->p_max_outer ? "outer" : "inner");
    field(f, 2, "a", r->a, "m", 0);
    field(f, 2, "b", r->b, "m", 0);
    field(f, 2, "tau0", r->tau0, "Pa", 0);
    field(f, 2, "z0", r->z0, "m", 0);
    fputs("  \"displacement\": {\"axial\": ", f);
    put_quantity(f, r->disp.axial, "m");
    inline_quantity(f, "radial", r->disp.radial, "m");
    inline_quantity(f, "tilt", r->disp.tilt, "rad");
    fputs("},\n", f);
    field_bool(f, 2, "truncated", r->truncated, 0);
    field(f, 2, "truncation", r->truncation, "m", 0);
    field_bool(f, 2, "truncation_checked", d->m->g.edge_angle_inner > 0.0 || d->m->g.edge_angle_outer > 0.0, 0);
    field(f, 2, "pressure_limit", d->m->p_limit, "Pa", 0);
    field(f, 2, "safety_pressure", r->safety_pressure, "1", 0);
    field(f, 2, "safety_load", r->safety_load, "1", 0);
    write_case(f, d);
    write_life(f, d);
    field(f, 2, "dg03_q_max", d->dg03, "N", 0);
    field(f, 2, "dg03_ratio", r->q_max > 0.0 ? d->dg03 / r->q_max : NAN, "1", 0);
    fprintf(f, "  \"loaded_contacts\": %d,\n", r->loaded_contacts);
    field_bool(f, 2, "floating", r->floating, 0);
    fprintf(f, "  \"iterations\": %d,\n", r->iterations);
    field(f, 2, "residual", r->residual, "1", 0);
    if (d->flex) write_flexible(f, d); /* only with a <structure>: the rigid cases' JSON as before */
    write_elements(f, d);
    fputs("}\n", f);
}

/* ---- a roller bearing (roller.h) ------------------------------------------------------- */

typedef struct {
    const sl_dutycycle_t *dc;
    const sl_bearing_t *b;
    const sl_roller_model_t *m;
    sl_raceway_load_t load;
    sl_roller_result_t r;
    sl_roller_life_t life;
    double *q;                      /* the slice loads of every row, rows x Z x ns */
    int has_case;                   /* case-depth and core-strength given: cs[] of the loaded rows */
    int case_decides;               /* the row needing the deepest case, -1 none loaded */
    sl_roller_case_t cs[SL_ROLLER_MAX_ROWS];
} roller_dist_t;

/* the case-core check of every loaded row at its largest line load, the run's (roller_pass.h) */
static int roller_case(roller_dist_t *d, sl_diag_t *diag)
{
    const sl_roller_model_t *m = d->m;
    d->case_decides = -1;
    d->has_case = m->g.case_depth > 0.0 && m->g.core_yield > 0.0;
    for (int r = 0; d->has_case && r < m->rows; r++) {
        d->cs[r].row = -1;
        if (!(d->r.row[r].line_max > 0.0))
            continue;
        int st = sl_roller_case_check(m, r, d->r.row[r].line_max, &d->cs[r], diag);
        if (st != SL_OK)
            return st;
        if (d->case_decides < 0 || d->cs[r].c.required_depth > d->cs[d->case_decides].c.required_depth)
            d->case_decides = r;
    }
    return SL_OK;
}

static int roller_case_short(const roller_dist_t *d)
{
    return d->case_decides >= 0 && !(d->cs[d->case_decides].c.required_depth <= d->cs[d->case_decides].c.given_depth);
}

static void write_roller_case(FILE *f, const roller_dist_t *d)
{
    put_key(f, 2, "case_depth");
    if (d->case_decides < 0) {
        fputs("null,\n", f);
        return;
    }
    fprintf(f, "{\"decides\": %d, \"ok\": %s, \"rows\": [", d->case_decides + 1, roller_case_short(d) ? "false" : "true");
    for (int r = 0, first = 1; r < d->m->rows; r++) {
        const sl_roller_case_t *k = &d->cs[r];
        if (k->row != r)
            continue;
        fprintf(f, "%s\n    {\"row\": %d, \"line_load\": ", first ? "" : ",", r + 1);
        first = 0;
        put_quantity(f, k->line_load, "N/m");
        inline_quantity(f, "p0", k->p0, "Pa");
        inline_quantity(f, "half_width", k->b, "m");
        inline_quantity(f, "tau_max", k->c.tau_max, "Pa");
        inline_quantity(f, "z_tau_max", k->c.z_tau_max, "m");
        inline_quantity(f, "tau_orthogonal", k->tau_ortho, "Pa");
        inline_quantity(f, "z_orthogonal", k->z_ortho, "m");
        inline_quantity(f, "required_depth", k->c.required_depth, "m");
        inline_quantity(f, "given_depth", k->c.given_depth, "m");
        fputs("}", f);
    }
    fputs("]},\n", f);
}

static void write_roller_rows(FILE *f, const roller_dist_t *d)
{
    static const char *const kinds[] = {"axial", "retaining", "radial", "crossed"};
    const sl_roller_model_t *m = d->m;
    fputs("  \"rows\": [\n", f);
    for (int r = 0; r < m->rows; r++) {
        const sl_roller_row_result_t *o = &d->r.row[r];
        fprintf(f, "    {\"row\": %d, \"kind\": \"%s\", \"rollers\": %d, \"loaded\": %d", r + 1, kinds[m->row[r].kind],
                m->row[r].z, o->loaded);
        inline_quantity(f, "q_max", o->q_max, "N");
        fprintf(f, ", \"q_max_index\": %d", o->q_max_roller);
        inline_quantity(f, "q_max_psi", o->q_max_psi, "rad");
        inline_quantity(f, "line_load_max", o->line_max, "N/m");
        inline_quantity(f, "p_max", o->p_max, "Pa");
        fprintf(f, ", \"p_max_index\": %d, \"p_max_slice\": %d", o->p_max_roller, o->p_max_slice);
        inline_quantity(f, "fa", o->fa, "N");
        inline_quantity(f, "fr", o->fr, "N");
        inline_quantity(f, "m", o->m, "N m");
        fprintf(f, "}%s\n", r + 1 < m->rows ? "," : "");
    }
    fputs("  ],\n", f);
}

static void write_roller_elements(FILE *f, const roller_dist_t *d)
{
    const sl_roller_model_t *m = d->m;
    int ns = m->slices, first = 1;
    size_t at = 0;
    fputs("  \"elements\": [\n", f);
    for (int r = 0; r < m->rows; r++)
        for (int j = 0; j < m->row[r].z; j++, at += (size_t)ns) {
            double psi = m->g.first_roller_angle + 2.0 * SL_PI * (double)j / (double)m->row[r].z, q = 0.0;
            psi = atan2(sin(psi), cos(psi));
            for (int k = 0; k < ns; k++)
                q += d->q[at + k];
            fprintf(f, "%s    {\"row\": %d, \"index\": %d", first ? "" : ",\n", r + 1, j);
            first = 0;
            inline_quantity(f, "psi", psi, "rad");
            inline_quantity(f, "q", q, "N");
            fputs(", \"slices\": {\"value\": [", f);
            for (int k = 0; k < ns; k++)
                fprintf(f, "%s%.9g", k ? ", " : "", d->q[at + k]);
            fputs("], \"unit\": \"N\"}}", f);
        }
    fputs("\n  ]\n", f);
}

static void write_roller_json(FILE *f, const roller_dist_t *d)
{
    const sl_roller_result_t *r = &d->r;
    static const char *const profiles[] = {"straight", "crowned", "logarithmic"};
    fputs("{\n  \"schema_version\": 2,\n", f);
    put_key(f, 2, "case");
    put_string(f, d->dc->path);
    fputs(",\n", f);
    put_key(f, 2, "bearing");
    put_string(f, d->b->name);
    fputs(",\n", f);
    fprintf(f, "  \"model\": \"rigid rings, roller slices (ISO/TS 16281 line contact, %d slice%s, %s profile), %s\",\n",
            d->m->slices, d->m->slices == 1 ? "" : "s", profiles[d->m->g.profile],
            d->m->g.arrangement == SL_ROLLER_CROSSED ? "crossed rollers" : "three-row rollers");
    fputs("  \"load\": {\"fa\": ", f);
    put_quantity(f, d->load.fa, "N");
    inline_quantity(f, "fr", d->load.fr, "N");
    inline_quantity(f, "m", d->load.m, "N m");
    fputs("},\n", f);
    field(f, 2, "q_max", r->q_max, "N", 0);
    fprintf(f, "  \"q_max_row\": %d,\n", r->q_max_row + 1);
    field(f, 2, "p_max", r->p_max, "Pa", 0);
    fprintf(f, "  \"p_max_row\": %d,\n", r->p_max_row + 1);
    fputs("  \"displacement\": {\"axial\": ", f);
    put_quantity(f, r->disp.axial, "m");
    inline_quantity(f, "radial", r->disp.radial, "m");
    inline_quantity(f, "tilt", r->disp.tilt, "rad");
    fputs("},\n", f);
    field(f, 2, "pressure_limit", d->m->p_limit, "Pa", 0);
    field(f, 2, "safety_pressure", r->safety_pressure, "1", 0);
    field(f, 2, "safety_load", r->safety_load, "1", 0);
    write_roller_case(f, d);
    fputs("  \"life\": {\n", f);
    field(f, 4, "l10r_revolutions", d->life.l10r * 1e6, "1", 0); /* 10^6 revolutions to revolutions */
    put_key(f, 4, "basis");
    put_string(f, "ISO/TS 16281 slice method from the slice loads, Lundberg-Palmgren line-contact ratings from the "
                  "geometry (no b_m, no hardness): information");
    fputs(",\n    \"raceways\": [\n", f);
    int n = d->m->g.arrangement == SL_ROLLER_CROSSED ? 4 : 6;
    for (int k = 0; k < n; k++) {
        fprintf(f, "      {\"raceway\": %d, \"ring\": \"%s\"", k / 2 + 1, k % 2 ? "outer" : "inner");
        inline_quantity(f, "qc", d->life.qc[k], "N");
        inline_quantity(f, "life_revolutions", d->life.life[k] * 1e6, "1");
        fprintf(f, "}%s\n", k + 1 < n ? "," : "");
    }
    fputs("    ]\n  },\n", f);
    field(f, 2, "pea_closed_form", sl_roller_pea_closed(d->m, &d->load), "N", 0);
    field_bool(f, 2, "floating", r->floating, 0);
    fprintf(f, "  \"iterations\": %d,\n", r->iterations);
    field(f, 2, "residual", r->residual, "1", 0);
    write_roller_rows(f, d);
    write_roller_elements(f, d);
    fputs("}\n", f);
}

static int roller_compute(roller_dist_t *d, sl_roller_model_t *m, sl_diag_t *diag)
{
    int st = sl_roller_model_init(m, &d->b->roller, diag);
    if (st == SL_OK)
        st = sl_roller_solve(m, &d->load, NULL, &d->r, diag);
    if (st == SL_ECHECK) /* no equilibrium found: not a verdict on the bearing */
        st = SL_EINTERNAL;
    if (st == SL_OK)
        st = sl_roller_life(m, &d->r.disp, &d->life, diag);
    if (st == SL_OK)
        st = roller_case(d, diag);
    size_t n = 0;
    for (int r = 0; st == SL_OK && r < m->rows; r++)
        n += (size_t)m->row[r].z * (size_t)m->slices;
    if (st == SL_OK && !(d->q = calloc(n, sizeof *d->q)))
        st = sl_diag_set(diag, SL_ENOMEM, NULL, 0, "distribution: out of memory");
    for (int r = 0, at = 0; st == SL_OK && r < m->rows; at += m->row[r].z * m->slices, r++)
        sl_roller_slices(m, r, &d->r.disp, d->q + at);
    sl_diag_default_file(diag, d->dc->path);
    return st;
}

/* the JSON of one load point (write(f, d)) to stdout, or to output published as a set guarded
 * against the case and every file it reads */
typedef void (*json_writer_t)(FILE *f, const void *d);

static int write_out(json_writer_t write, const void *d, const sl_dutycycle_t *dc, const char *input,
                     const char *output, sl_diag_t *diag)
{
    if (!output) {
        write(stdout, d);
        if (fflush(stdout) != 0 || ferror(stdout))
            return sl_diag_set(diag, SL_EIO, "stdout", 0, "write error");
        return SL_OK;
    }
    sl_outset_t *set = sl_outset_new(diag);
    if (!set)
        return diag->status;
    sl_output_t out = {0};
    int st = sl_run_protect_inputs(set, input, dc, diag);
    if (st == SL_OK)
        st = sl_output_open(&out, set, output, diag);
    if (st == SL_OK) {
        write(out.fp, d);
        st = sl_output_commit(&out, diag);
    }
    if (st == SL_OK)
        st = sl_outset_publish(set, diag);
    sl_outset_free(set);
    return st;
}

static void write_ball(FILE *f, const void *d) { write_json(f, d); }
static void write_roller(FILE *f, const void *d) { write_roller_json(f, d); }

/* the roller bearing's command after the case is read: 1 when the load point fails the pressure */
static int roller_distribution(const sl_dutycycle_t *dc, const sl_bearing_t *b, const sl_raceway_load_t *load,
                               const dist_args_t *a, sl_diag_t *diag)
{
    roller_dist_t d;
    memset(&d, 0, sizeof d);
    d.dc = dc;
    d.b = b;
    d.load = *load;
    sl_roller_model_t *m = malloc(sizeof *m);
    int st = m ? SL_OK : sl_diag_set(diag, SL_ENOMEM, NULL, 0, "distribution: out of memory");
    d.m = m;
    if (st == SL_OK)
        st = roller_compute(&d, m, diag);
    if (st == SL_OK)
        st = write_out(write_roller, &d, d.dc, a->input, a->output, diag);
    int code = sl_status_exit_code(st);
    if (st != SL_OK)
        cli_error(diag);
    else {
        if (!a->common.quiet)
            fprintf(stderr, "slewlife: %s: bearing %s: q_max %.6g N (row %d), p_max %.6g MPa (row %d), load safety "
                    "%.4g against %.6g MPa; Pea (closed form) %.6g N\n", a->input, b->name, d.r.q_max, d.r.q_max_row + 1,
                    d.r.p_max * 1e-6, d.r.p_max_row + 1, d.r.safety_load, m->p_limit * 1e-6,
                    sl_roller_pea_closed(m, load));
        for (int r = 0; !a->common.quiet && d.case_decides >= 0 && r < m->rows; r++)
            if (d.cs[r].row == r)
                fprintf(stderr, "slewlife: %s: bearing %s: row %d: case depth required %.3g mm against %.3g mm (line "
                        "load %.4g N/mm, p0 %.0f MPa)%s\n", a->input, b->name, r + 1, d.cs[r].c.required_depth * 1e3,
                        d.cs[r].c.given_depth * 1e3, d.cs[r].line_load * 1e-3, d.cs[r].p0 * 1e-6,
                        r == d.case_decides ? ": decides" : "");
        code = d.r.safety_pressure < 1.0 || roller_case_short(&d);
    }
    free(d.q);
    free(m);
    return code;
}

/* ---- the command ------------------------------------------------------------------------ */

/* the flexible rings at the same load (ring.h), and the case-core check at their q_max */
static int compute_flexible(dist_t *d, const sl_raceway_model_t *m, sl_diag_t *diag)
{
    size_t n = (size_t)(m->rows * m->g.balls);
    d->fq1 = calloc(4 * n, sizeof *d->fq1);
    if (!d->fq1) return sl_diag_set(diag, SL_ENOMEM, NULL, 0, "distribution: out of memory");
    d->fq2 = d->fq1 + n;
    d->fw = d->fq2 + n;
    d->ff = d->fw + n;
    sl_ring_model_t rm;
    sl_ring_t *rings;
    int st = sl_ring_structure_open(&d->b->structure, &rings, diag);
    if (st == SL_OK) st = sl_ring_model_init(&rm, m, &rings[0], &rings[1], diag);
    if (st == SL_OK) {
        st = sl_ring_solve(m, &rm, &d->load, &d->fr, d->fq1, d->fq2, d->fw, d->ff, diag);
        sl_ring_model_free(&rm);
    }
    for (int k = 0; k < 2 && st == SL_OK; k++) /* a condensed ring's bolts from its bolt block (ring.h) */
        if (rings[k].kind == SL_RING_CONDENSED && (d->fe_count[k] = rings[k].bolt_nodes) > 0)
            st = sl_ring_condensed_bolt_forces(&rings[k], m, 0.0, d->ff, NULL, &d->fe_force[k], &d->fe_psi[k], diag),
            d->fe_bolts[k] = st == SL_OK;
    if (rings) sl_ring_structure_close(&d->b->structure, rings);
    if (st == SL_ECHECK) /* no equilibrium found: not a verdict on the bearing */
        st = SL_EINTERNAL;
    if (st == SL_OK && d->has_case) { /* the most loaded contact of the flexible rings, as result_from */
        sl_raceway_result_t rf = d->r;
        const sl_raceway_contact_t *c = m->inner.p_coef >= m->outer.p_coef ? &m->inner : &m->outer;
        double qc = cbrt(d->fr.q_max);
        rf.q_max = d->fr.q_max;
        rf.p_max = c->p_coef * qc;
        rf.a = c->a_coef * qc;
        rf.b = c->b_coef * qc;
        rf.tau0 = c->tau0_ratio * rf.p_max;
        rf.z0 = c->z0_ratio * rf.b;
        st = sl_raceway_case_check(m, &rf, &d->fcs, diag);
    }
    d->flex = st == SL_OK;
    return st;
}

static int compute(dist_t *d, sl_raceway_model_t *m, sl_diag_t *diag)
{
    sl_bearing_ratings_t ratings;
    int st = sl_raceway_model_init(m, &d->b->raceway, diag);
    if (st == SL_OK) /* the contact ratings from the bearing's Ca, as the sizing's (ISO/TS 16281) */
        st = sl_bearing_ratings(d->b, &ratings, diag);
    if (st == SL_OK)
        st = sl_raceway_model_rate(m, ratings.ca, diag);
    if (st == SL_OK)
        d->ca = ratings.ca;
    if (st != SL_OK) {
        sl_diag_default_file(diag, d->dc->path);
        return st;
    }
    st = sl_raceway_solve(m, &d->load, NULL, &d->r, diag);
    if (st == SL_ECHECK) /* no equilibrium found: not a verdict on the bearing */
        st = SL_EINTERNAL;
    if (st == SL_OK)
        st = sl_raceway_life(m, &d->r.disp, &d->life, diag);
    d->has_case = m->g.core_yield > 0.0;
    if (st == SL_OK && d->has_case)
        st = sl_raceway_case_check(m, &d->r, &d->cs, diag);
    d->dg03 = sl_raceway_dg03_qmax(&m->g, &d->load);
    size_t n = (size_t)(m->rows * m->g.balls);
    d->q1 = calloc(4 * n, sizeof *d->q1);
    if (st == SL_OK && !d->q1)
        st = sl_diag_set(diag, SL_ENOMEM, NULL, 0, "distribution: out of memory");
    if (st == SL_OK) {
        d->q2 = d->q1 + n;
        d->a1 = d->q2 + n;
        d->a2 = d->a1 + n;
        sl_raceway_elements(m, &d->r.disp, d->q1, d->q2, d->a1, d->a2);
    }
    if (st == SL_OK && d->b->has_structure)
        st = compute_flexible(d, m, diag);
    sl_diag_default_file(diag, d->dc->path);
    return st;
}

/* 1 when the load point fails a check of the raceway */
static int failed(const dist_t *d)
{
    if (d->flex) /* with this structure: the flexible rings decide */
        return d->fr.safety_pressure < 1.0 || d->fr.truncated ||
               (d->has_case && d->m->g.case_depth > 0.0 && !d->fcs.ok) || deflection_verdict(d) == 0;
    return d->r.safety_pressure < 1.0 || d->r.truncated ||
           (d->has_case && d->m->g.case_depth > 0.0 && !d->cs.ok);
}

static void summary(const dist_t *d, const dist_args_t *a)
{
    const sl_raceway_result_t *r = &d->r;
    if (a->common.verbose)
        for (size_t k = 0; k < d->dc->n_defaults; k++)
            fprintf(stderr, "slewlife: %s: note: %s\n", d->dc->path, d->dc->defaults[k]);
    if (a->common.quiet)
        return;
    char safety[32]; /* no contact loaded: no safety to speak of */
    if (isfinite(r->safety_pressure))
        snprintf(safety, sizeof safety, "%.4g", r->safety_pressure);
    else
        snprintf(safety, sizeof safety, "none (no contact loaded)");
    fprintf(stderr, "slewlife: %s: bearing %s: q_max %.6g N (pair %d, psi %.4g deg, contact angle %.4g deg), "
            "p_max %.6g MPa, safety %s against %.6g MPa%s%s; DG03 q_max %.6g N\n", a->input, d->b->name,
            r->q_max, r->q_max_pair, r->q_max_psi * DEG, r->contact_angle * DEG, r->p_max * 1e-6,
            safety, d->m->p_limit * 1e-6, r->truncated ? ", truncated" : "",
            d->has_case && d->m->g.case_depth > 0.0 && !d->cs.ok ? ", case too shallow" : "", d->dg03);
    if (d->flex) {
        static const char *const verdict[] = {"not verified", "fail", "pass"};
        fprintf(stderr, "slewlife: %s: bearing %s with this structure: q_max %.6g N (%.4g x rigid, psi %.4g deg), "
                "p_max %.6g MPa, safety %.4g%s%s; ring deflection inner %.4g mm, outer %.4g mm: structure_deflection "
                "%s\n", a->input, d->b->name, d->fr.q_max, d->fr.ratio, d->fr.q_max_psi * DEG, d->fr.p_max * 1e-6,
                d->fr.safety_pressure, d->fr.truncated ? ", truncated" : "",
                d->has_case && d->m->g.case_depth > 0.0 && !d->fcs.ok ? ", case too shallow" : "",
                d->fr.deflection_max[0] * 1e3, d->fr.deflection_max[1] * 1e3, verdict[deflection_verdict(d) + 1]);
    }
}

int cli_distribution(int argc, char **argv)
{
    dist_args_t a;
    dist_t d;
    memset(&d, 0, sizeof d);
    int rc = parse_args(argc, argv, &a, &d.load);
    if (rc)
        return rc < 0 ? 0 : rc;
    sl_diag_t diag;
    sl_diag_clear(&diag);
    sl_dutycycle_t dc;
    rc = cli_load_case(a.input, &dc, &diag);
    if (rc)
        return rc;
    int st = SL_OK;
    d.dc = &dc;
    sl_raceway_model_t *m = malloc(sizeof *m);
    if (!m)
        st = sl_diag_set(&diag, SL_ENOMEM, NULL, 0, "distribution: out of memory");
    else if (!(d.b = pick_bearing(&dc, a.bearing, &diag)))
        st = diag.status;
    d.m = m;
    if (st == SL_OK && d.b->has_roller_raceway) {
        int code = roller_distribution(&dc, d.b, &d.load, &a, &diag);
        free(m);
        sl_dutycycle_clear(&dc);
        return code;
    }
    if (st == SL_OK)
        st = compute(&d, m, &diag);
    if (st == SL_OK)
        st = write_out(write_ball, &d, d.dc, a.input, a.output, &diag);
    int code = sl_status_exit_code(st);
    if (st != SL_OK)
        cli_error(&diag);
    else {
        summary(&d, &a);
        code = failed(&d);
    }
    free(d.q1);
    free(d.fq1);
    free(m);
    sl_dutycycle_clear(&dc);
    return code;
}
