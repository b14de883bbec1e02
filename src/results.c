/* results.c — the JSON results file.  Keys are an interface: change them only together
 * with SL_RESULTS_SCHEMA_VERSION.  Numbers are written with %.17g (C locale). */
#include "results.h"

#include <stdio.h>
#include <string.h>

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
    size_t imin = 0, imax = 0;
    for (size_t i = 1; i < n; i++) {
        if (v[i] < v[imin]) imin = i;
        if (v[i] > v[imax]) imax = i;
    }
    fprintf(f, "        \"%s\": {\"min\": %.17g, \"t_min\": %.17g, \"max\": %.17g, \"t_max\": %.17g}%s\n",
            name, v[imin], t[imin], v[imax], t[imax], last ? "" : ",");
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
    fprintf(f, "  ],\n  \"warnings\": [");
    for (size_t w = 0; w < dc->n_warnings; w++) {
        fprintf(f, "%s\n    ", w ? "," : "");
        json_string(f, dc->warning[w]);
    }
    fprintf(f, "%s]\n}\n", dc->n_warnings ? "\n  " : "");
    return sl_output_commit(&out, diag);
}
