/* SPDX-License-Identifier: Apache-2.0 */
/* dutycycle_measured.c — <cycle><measured file= format= step= step-tolerance=><column .../>:
 * a working cycle whose samples come from a file (measured.h).  The file is read once here
 * (every row checked, counted, hashed), so `validate` refuses a bad file as `run` does; the
 * cycle gets one phase "measured" over the file's time span, so the duty, the pages and the
 * JSON treat it as a computed cycle. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "base.h"
#include "dutycycle_internal.h"
#include "measured.h"

/* the file, relative to the case's folder (as <candidates catalogue=>) */
static int resolve(loader_t *ld, const xmlNode *node, sl_measured_t *m)
{
    const char *slash = strrchr(ld->path, '/');
    int n;
    if (m->file[0] == '/' || !slash)
        n = snprintf(m->path, sizeof m->path, "%s", m->file);
    else
        n = snprintf(m->path, sizeof m->path, "%.*s/%s", (int)(slash - ld->path), ld->path, m->file);
    if (n < 0 || (size_t)n >= sizeof m->path)
        return dcx_fail(ld, node, "measured@file: the path with this file's folder is longer than %d bytes",
                        SL_PATH_MAX - 1);
    return SL_OK;
}

static int read_columns(loader_t *ld, const xmlNode *node, sl_measured_t *m)
{
    int st;
    for (const xmlNode *c = node->children; c; c = c->next) {
        if (!dcx_is_element(c, "column"))
            continue;
        if (m->n_columns == SL_MEASURED_MAX_COLUMNS)
            return dcx_fail(ld, c, "measured: more than %d columns", SL_MEASURED_MAX_COLUMNS);
        sl_measured_column_t *col = &m->column[m->n_columns];
        if ((st = dcx_attr_string(ld, c, "measured: column", "quantity", col->quantity, sizeof col->quantity, NULL)) ||
            (st = dcx_attr_string(ld, c, "measured: column", "name", col->name, sizeof col->name, NULL)) ||
            (st = dcx_attr_string(ld, c, "measured: column", "unit", col->unit, sizeof col->unit, NULL)))
            return st;
        sl_diag_t d;
        if (sl_measured_column_kind(col->quantity, m->n_joints, col, &d) != SL_OK)
            return dcx_fail(ld, c, "measured: column@quantity: %s", d.message);
        if (!col->name[0])
            return dcx_fail(ld, c, "measured: column '%s'@name: is empty", col->quantity);
        m->n_columns++;
    }
    return SL_OK;
}

/* the one phase of a measured cycle: its time span, no laws to evaluate (the file gives the
 * samples), no payload, the lubricant's temperature */
static int measured_phase(loader_t *ld, sl_cycle_t *cy, const sl_measured_t *m)
{
    cy->n_phases = 1;
    cy->phase = calloc(1, sizeof *cy->phase);
    sl_phase_t *ph = cy->phase;
    if (ph)
        ph->joint = calloc(cy->n_joints, sizeof *ph->joint);
    if (!ph || !ph->joint)
        return sl_diag_set(ld->diag, SL_ENOMEM, ld->path, 0, "cycle '%s': out of memory", cy->name);
    snprintf(ph->name, sizeof ph->name, "measured");
    ph->start = m->t_first;
    ph->duration = m->t_last - m->t_first;
    ph->n_steps = m->n_samples - 1;
    ph->step = m->step > 0.0 ? m->step : ph->duration / (double)ph->n_steps; /* the mean step */
    ph->payload = -1;
    ph->temperature = NAN;
    return SL_OK;
}

/* a slewing angle in deg that spans less than a full turn would in rad: an encoder in rad
 * declared deg (standards/plausibility.csv: slew-excursion); warned, since a small oscillation
 * is a duty too */
static int check_slew_excursion(loader_t *ld, const xmlNode *node, const sl_cycle_t *cy, const sl_measured_t *m)
{
    for (size_t c = 0; c < m->n_columns; c++) {
        const sl_measured_column_t *col = &m->column[c];
        if (col->kind != SL_MQ_Q || col->index != 0 || fabs(col->scale - SL_PI / 180.0) > 1e-15)
            continue;
        char field[256];
        snprintf(field, sizeof field, "cycle '%s': measured: column '%s' (q1, the slewing angle, in deg): its "
                 "range over the file", cy->name, col->name);
        return dcx_plausible(ld, node, field, "slew-excursion", (m->q1_max - m->q1_min) * 180.0 / SL_PI, "unit");
    }
    return SL_OK;
}

int dcx_read_measured(loader_t *ld, const xmlNode *node, sl_cycle_t *cy, sl_measured_t *m)
{
    int st, has_step, has_tol;
    char format[8] = "csv";
    memset(m, 0, sizeof *m);
    m->n_joints = ld->dc->machine.n_bodies;
    cy->n_joints = m->n_joints;
    if ((st = dcx_attr_string(ld, node, "measured", "file", m->file, sizeof m->file, NULL)) ||
        (st = dcx_attr_string(ld, node, "measured", "format", format, sizeof format, NULL)) ||
        (st = dcx_attr_number(ld, node, "measured@", "step", &m->step, &has_step)) ||
        (st = dcx_attr_number(ld, node, "measured@", "step-tolerance", &m->step_tolerance, &has_tol)))
        return st;
    m->format = strcmp(format, "hdf5") == 0 ? SL_MEASURED_HDF5 : SL_MEASURED_CSV;
    if (has_step && !(m->step > 0.0))
        return dcx_fail(ld, node, "measured@step: must be > 0 s, got %g", m->step);
    if (has_tol && !(m->step_tolerance >= 0.0 && (!has_step || m->step_tolerance < m->step)))
        return dcx_fail(ld, node, "measured@step-tolerance: must be >= 0 s and below the step, got %g", m->step_tolerance);
    if (has_tol && !has_step)
        return dcx_fail(ld, node, "measured@step-tolerance: given without a step to check");
    if (has_step && !has_tol)
        m->step_tolerance = 1e-3 * m->step; /* a logger's clock: 0.1 % of the step; a dropped sample is 100 % */
    if ((st = resolve(ld, node, m)) || (st = read_columns(ld, node, m)))
        return st;
    sl_diag_t d;
    if (sl_measured_check_columns(m, ld->path, &d) != SL_OK)
        return dcx_fail(ld, node, "%s", d.message);
    sl_measured_set_lambda_sources(m); /* which lambdas the columns give, which are taken: the report prints it */
    if ((st = ld->light_measured ? sl_measured_open_light(m, ld->diag) : sl_measured_scan(m, ld->diag)) != SL_OK)
        return st; /* the diagnostic names the measured file and its line */
    if (ld->samples + (double)m->n_samples > (double)SL_DUTYCYCLE_MAX_SAMPLES + 1.0)
        return dcx_fail(ld, node, "measured@file: %zu samples make %.0f in all cycles, more than the %lu that `run` "
                        "streams in about ten minutes", m->n_samples, ld->samples + (double)m->n_samples,
                        SL_DUTYCYCLE_MAX_SAMPLES);
    ld->samples += (double)m->n_samples;
    m->present = 1;
    if (!m->light && (st = check_slew_excursion(ld, node, cy, m))) /* a light open has no range of q1 */
        return st;
    return measured_phase(ld, cy, m);
}
