/* SPDX-License-Identifier: Apache-2.0 */
/* dutycycle_structure.c — the <structure> of a <raceway>: the rings' elasticity and their
 * companion structures for the load distribution on flexible rings (ring.h): each <ring>'s
 * section (a rectangle or given properties), its structure's stiffness (uniform or a table),
 * the bolts, the face's waviness or measured flatness, or a condensed matrix's file; the maker's
 * permissible deflection.  Every value is range-checked here, naming the attribute; the model
 * (sl_ring_structure_model) is built by the analysis, which reads the matrix files. */
#include "dutycycle_internal.h"

#include "base.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

/* an optional attribute in [lo, hi] (lo open when open_lo), scaled; *present says whether given */
static int number_in(loader_t *ld, const xmlNode *node, const char *field, const char *name, double scale, double lo,
                     double hi, int open_lo, double *out, int *present)
{
    double v;
    int st = dcx_attr_number(ld, node, field, name, &v, present);
    if (st || !*present) return st;
    v *= scale;
    if (!((open_lo ? v > lo : v >= lo) && v <= hi))
        return dcx_fail(ld, node, "%s%s: %g (SI) is out of range; allowed: %s%g ... %g (SI)", field, name, v,
                        open_lo ? "above " : "", lo, hi);
    *out = v;
    return SL_OK;
}

static int integer_in(loader_t *ld, const xmlNode *node, const char *field, const char *name, int lo, int hi, int *out,
                      int *present)
{
    double v = 0.0;
    int st = number_in(ld, node, field, name, 1.0, lo, hi, 0, &v, present);
    if (st || !*present) return st;
    if (v != floor(v)) return dcx_fail(ld, node, "%s%s: %g must be a whole number", field, name, v);
    *out = (int)v;
    return SL_OK;
}

/* the stress units (the schema's stressUnit) */
static int stress_unit(loader_t *ld, const xmlNode *node, const char *field, double *scale)
{
    char buf[16];
    int present, st;
    *scale = 1.0;
    if ((st = dcx_attr_string(ld, node, field, "stress-unit", buf, sizeof buf, &present)) || !present) return st;
    if (strcmp(buf, "Pa") == 0) return SL_OK;
    if (strcmp(buf, "MPa") == 0 || strcmp(buf, "GPa") == 0) {
        *scale = buf[0] == 'M' ? 1e6 : 1e9;
        return SL_OK;
    }
    return dcx_fail(ld, node, "%sstress-unit: unknown unit '%s' (Pa, MPa or GPa)", field, buf);
}

/* a file attribute resolved against the case file's folder */
static int file_attr(loader_t *ld, const xmlNode *node, const char *field, const char *name, char *out, size_t cap,
                     int *present)
{
    char file[SL_PATH_MAX];
    int st = dcx_attr_string(ld, node, field, name, file, sizeof file, present);
    out[0] = '\0';
    if (st || !*present) return st;
    const char *slash = strrchr(ld->path, '/');
    int n = file[0] == '/' || !slash ? snprintf(out, cap, "%s", file)
                                      : snprintf(out, cap, "%.*s/%s", (int)(slash - ld->path), ld->path, file);
    if (n < 0 || (size_t)n >= cap) return dcx_fail(ld, node, "%s%s: the path is longer than %zu bytes", field, name, cap);
    return SL_OK;
}

/* the points of a table (<stiffness angle value> or <flatness angle height>) */
static int read_table(loader_t *ld, const xmlNode *ring, const char *field, const char *element, const char *value,
                      double angle_scale, double value_scale, int positive, sl_ring_table_t *t)
{
    t->n = 0;
    for (const xmlNode *c = ring->children; c; c = c->next) {
        if (!dcx_is_element(c, element)) continue;
        double a, v;
        int st;
        if ((st = dcx_attr_required(ld, c, field, "angle", &a)) || (st = dcx_attr_required(ld, c, field, value, &v)))
            return st;
        a *= angle_scale, v *= value_scale;
        if (t->n >= SL_RING_MAX_POINTS)
            return dcx_fail(ld, c, "%s<%s>: more than %d points", field, element, SL_RING_MAX_POINTS);
        if (!(a >= 0.0 && a < 2.0 * SL_PI) || (t->n > 0 && !(a > t->angle[t->n - 1])))
            return dcx_fail(ld, c, "%s<%s>@angle: %g deg; the angles must ascend in 0 ... 360 deg", field, element,
                            a * 180.0 / SL_PI);
        if (positive ? !(v >= 1e4 && v <= 1e18) : !(fabs(v) <= 5e-3))
            return dcx_fail(ld, c, "%s<%s>@%s: %g (SI) is out of range; allowed: %s", field, element, value, v,
                            positive ? "1e4 ... 1e18 N/m per m" : "-5 ... 5 mm");
        t->angle[t->n] = a;
        t->value[t->n++] = v;
    }
    return SL_OK;
}

static int read_section(loader_t *ld, const xmlNode *node, const char *f, double ls, sl_ring_t *r)
{
    double w = 0.0, h = 0.0;
    int has_w, has_h, has_a, has_i, has_j, has_z, st;
    if ((st = number_in(ld, node, f, "width", ls, 1e-3, 1.0, 0, &w, &has_w)) ||
        (st = number_in(ld, node, f, "height", ls, 1e-3, 1.0, 0, &h, &has_h)) ||
        (st = number_in(ld, node, f, "area", ls * ls, 0.0, 1.0, 0, &r->area, &has_a)) ||
        (st = number_in(ld, node, f, "i-bending", pow(ls, 4.0), 0.0, 0.1, 1, &r->i_bending, &has_i)) ||
        (st = number_in(ld, node, f, "torsion", pow(ls, 4.0), 0.0, 0.1, 1, &r->torsion, &has_j)) ||
        (st = number_in(ld, node, f, "i-inplane", pow(ls, 4.0), 0.0, 0.1, 1, &r->i_inplane, &has_z)))
        return st;
    if (has_w && has_z)
        return dcx_fail(ld, node, "%si-inplane: give the section as width and height or as properties, not both", f);
    if (has_w != has_h) return dcx_fail(ld, node, "%swidth and height: a rectangular section needs both", f);
    if (has_w && (has_i || has_j))
        return dcx_fail(ld, node, "%si-bending, torsion: give the section as width and height or as properties, "
                        "not both", f);
    if (!has_w && !(has_i && has_j))
        return dcx_fail(ld, node, "%si-bending and torsion (or width and height) are required for the curved beam "
                        "(or give condensed)", f);
    if (has_w) {
        double a;
        sl_ring_rectangle(w, h, &a, &r->i_bending, &r->torsion, NULL);
        r->i_inplane = h * w * w * w / 12.0; /* about the axis-parallel axis: h b^3 / 12, b radial (bending in plane) */
        if (!has_a) r->area = a;
    }
    return SL_OK;
}

/* frame: the machine's frame the ring's structure is fixed to (ring.h), upper by default (the
 * closest to the structure that turned with the load before it could be given), noted where its
 * angles matter (a table, a waviness, a condensed matrix) */
static int read_frame(loader_t *ld, const xmlNode *node, const char *f, const char *side, int turns, int rotates,
                      sl_ring_t *r)
{
    char frame[16];
    int present, st;
    if ((st = dcx_attr_string(ld, node, f, "frame", frame, sizeof frame, &present))) return st;
    r->frame = SL_RING_FRAME_UPPER;
    if (present && strcmp(frame, "lower") == 0) r->frame = SL_RING_FRAME_LOWER;
    else if (present && strcmp(frame, "upper") != 0)
        return dcx_fail(ld, node, "%sframe: upper or lower, not '%s'", f, frame);
    /* the ring fixed to the upper carriage turns with the load; the one on the undercarriage rotates
     * against it (ISO/TS 16281's rotating ring): a given frame must agree with <raceway> rotating-ring */
    if (present && (r->frame == SL_RING_FRAME_UPPER) == rotates)
        return dcx_fail(ld, node, "%sframe: the %s ring fixed to the %s turns %s the load, but the raceway's "
                        "rotating-ring (given or by default inner) makes it the ring that %s: set rotating-ring to the "
                        "ring on the undercarriage", f, side, rotates ? "upper carriage" : "undercarriage",
                        rotates ? "with" : "against", rotates ? "rotates against the load" : "stands with the load");
    if (!present && turns) {
        char note[160];
        snprintf(note, sizeof note, "structure: the %s ring's structure fixed to the upper carriage (frame=\"upper\": "
                 "its angles turn with the boom, not with q1) where frame is not given", side);
        dcx_note_default(ld, "%s", note);
    }
    return SL_OK;
}

static int read_ring(loader_t *ld, const xmlNode *node, const char *bf, double ls, double ss, int rotating,
                     sl_ring_structure_t *s, int *seen)
{
    static const char *const sides[] = {"inner", "outer"};
    char side[16], f[160], mu[16];
    int present, st;
    snprintf(f, sizeof f, "%s raceway/structure/ring@", bf);
    if ((st = dcx_attr_string(ld, node, f, "side", side, sizeof side, &present))) return st;
    int k = present && strcmp(side, "outer") == 0 ? 1 : 0;
    if (!present || (k == 0 && strcmp(side, "inner") != 0))
        return dcx_fail(ld, node, "%sside: inner or outer is required", f);
    if (seen[k]) return dcx_fail(ld, node, "%sside: the %s ring is given twice", f, sides[k]);
    seen[k] = 1;
    snprintf(f, sizeof f, "%s raceway/structure/ring[%s]@", bf, sides[k]);
    sl_ring_t *r = &s->ring[k];
    memset(r, 0, sizeof *r);
    r->kind = SL_RING_BEAM;
    double as;
    int has_c, has_k, has_b, has_n, has_wave, has_order, has_r;
    if ((st = dcx_attr_unit(ld, node, f, "angle-unit", SL_UNIT_ANGLE, &as)) ||
        (st = file_attr(ld, node, f, "condensed", s->condensed[k], sizeof s->condensed[k], &has_c)) ||
        (st = file_attr(ld, node, f, "condensed-angles", s->condensed_angles[k], sizeof s->condensed_angles[k],
                        &present)))
        return st;
    if (present && !has_c) return dcx_fail(ld, node, "%scondensed-angles: belongs to a condensed (.mtx) file", f);
    s->matrix_scale[k] = 1.0;
    if ((st = dcx_attr_string(ld, node, f, "matrix-unit", mu, sizeof mu, &present))) return st;
    if (present && !has_c) return dcx_fail(ld, node, "%smatrix-unit: belongs to a condensed matrix", f);
    if (present) { /* a stiffness (kind 1) or a compliance (kind 2), the unit table's (base/units.h) */
        double stiff = sl_unit_factor(SL_UNIT_STIFFNESS, mu), comp = sl_unit_factor(SL_UNIT_COMPLIANCE, mu);
        s->matrix_kind[k] = stiff > 0.0 ? 1 : comp > 0.0 ? 2 : 0;
        s->matrix_scale[k] = stiff > 0.0 ? stiff : comp > 0.0 ? comp : 1.0;
    }
    if (present && !s->matrix_kind[k]) return dcx_fail(ld, node, "%smatrix-unit: unknown unit '%s'", f, mu);
    if ((st = number_in(ld, node, f, "radius", ls, 0.05, 10.0, 0, &r->radius, &present)) ||
        (st = number_in(ld, node, f, "youngs-modulus", ss, 50e9, 500e9, 0, &r->youngs_modulus, &present)) ||
        (st = number_in(ld, node, f, "stiffness", ss, 1e4, 1e18, 0, &r->foundation, &has_k)) ||
        (st = number_in(ld, node, f, "radial-stiffness", ss, 1e4, 1e18, 0, &r->radial_foundation, &has_r)) ||
        (st = number_in(ld, node, f, "bolt-stiffness", 1.0, 1e6, 1e12, 0, &r->bolt_stiffness, &has_b)) ||
        (st = integer_in(ld, node, f, "bolts", 3, 1000, &r->bolts, &has_n)) ||
        (st = number_in(ld, node, f, "waviness-amplitude", ls, -5e-3, 5e-3, 0, &r->wave_amplitude, &has_wave)) ||
        (st = integer_in(ld, node, f, "waviness-order", 0, 100, &r->wave_order, &has_order)) ||
        (st = number_in(ld, node, f, "waviness-phase", as, -2.0 * SL_PI, 2.0 * SL_PI, 0, &r->wave_phase, &present)))
        return st;
    if (has_b != has_n) return dcx_fail(ld, node, "%sbolt-stiffness and bolts: give both or neither", f);
    if ((has_order || present) && !has_wave)
        return dcx_fail(ld, node, "%swaviness-order, waviness-phase: belong to a waviness-amplitude", f);
    if (has_wave && !has_order) {
        r->wave_order = 2;
        dcx_note_default(ld, "structure: waviness of order 2 (an oval face) where waviness-order is not given");
    }
    if ((st = read_table(ld, node, f, "stiffness", "value", as, ss, 1, &r->foundation_table)) ||
        (st = read_table(ld, node, f, "flatness", "height", as, ls, 0, &r->flatness)))
        return st;
    if (has_wave && r->flatness.n > 0)
        return dcx_fail(ld, node, "%swaviness-amplitude: give a waviness or measured <flatness> points, not both", f);
    if ((st = read_frame(ld, node, f, sides[k], has_c || r->foundation_table.n > 0 || has_wave || r->flatness.n > 0,
                         (int)rotating == k, r)))
        return st;
    if (has_c) { /* level 2: the matrix stands for ring and structure */
        if (has_k || r->foundation_table.n > 0 || has_b || has_r)
            return dcx_fail(ld, node, "%scondensed: the matrix is ring and structure; stiffness, radial-stiffness, "
                            "<stiffness> points and bolts belong to the beam model", f);
        r->kind = SL_RING_CONDENSED;
        return SL_OK;
    }
    if ((st = read_section(ld, node, f, ls, r))) return st;
    if (has_r && !(r->i_inplane > 0.0))
        dcx_note_default(ld, "structure: a ring's in-plane I taken as its i-bending where i-inplane is not given");
    if (has_k == (r->foundation_table.n > 0))
        return dcx_fail(ld, node, "%sstiffness: give the structure's stiffness per unit length either uniform "
                        "(stiffness) or as <stiffness> points", f);
    if (!(r->youngs_modulus > 0.0))
        dcx_note_default(ld, "structure: rings of steel, E = 207 GPa, G = E / 2.6, where youngs-modulus is not given");
    return SL_OK;
}

int dcx_read_ring_structure(loader_t *ld, const xmlNode *raceway, sl_bearing_t *b)
{
    const xmlNode *node = dcx_child(raceway, "structure");
    b->has_structure = 0;
    if (!node) return SL_OK;
    char bf[96], f[160];
    snprintf(bf, sizeof bf, "bearing '%s':", b->name);
    snprintf(f, sizeof f, "%s raceway/structure@", bf);
    sl_ring_structure_t *s = &b->structure;
    memset(s, 0, sizeof *s);
    double ls, ss;
    int present, st, seen[2] = {0, 0};
    if ((st = dcx_attr_unit(ld, node, f, "unit", SL_UNIT_LENGTH, &ls)) || (st = stress_unit(ld, node, f, &ss)) ||
        (st = number_in(ld, node, f, "permissible-deflection", ls, 0.0, 10e-3, 1, &s->permissible_deflection,
                        &present)) ||
        (st = dcx_attr_string(ld, node, f, "deflection-source", s->deflection_source, sizeof s->deflection_source,
                              &present)))
        return st;
    if (present && !(s->permissible_deflection > 0.0))
        return dcx_fail(ld, node, "%sdeflection-source: names the source of permissible-deflection, not given", f);
    for (const xmlNode *c = node->children; c; c = c->next)
        if (dcx_is_element(c, "ring") && (st = read_ring(ld, c, bf, ls, ss, (int)b->raceway.rotating_ring, s, seen))) return st;
    if (!seen[0] && !seen[1]) return dcx_fail(ld, node, "%s <structure> needs a <ring>", bf);
    if (!(s->permissible_deflection > 0.0))
        dcx_note_default(ld, "structure: no permissible-deflection: the check structure_deflection is not verified");
    b->has_structure = 1;
    return SL_OK;
}
