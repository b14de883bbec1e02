/* SPDX-License-Identifier: Apache-2.0 */
/* dutycycle_internal.h — the XML helpers shared by the files of the dutycycle module
 * (dutycycle.c reads the machine and the cycles, dutycycle_sizing.c the structure, bearings,
 * lubricant and duty, dutycycle_xml.c holds parsing, validation, numbers, units and errors).
 * Not part of the module's interface. */
#ifndef SL_DUTYCYCLE_INTERNAL_H
#define SL_DUTYCYCLE_INTERNAL_H

#include <stddef.h>

#include <libxml/tree.h>

#include "dutycycle.h"
#include "units.h"

typedef struct {
    const char *path;
    sl_diag_t *diag;
    sl_dutycycle_t *dc;
    int failed;          /* a libxml2 error was already recorded */
    double samples;      /* samples of the cycles read so far, all cycles together */
    int has_tool;        /* the last body has a tool point */
    long conformity_line; /* the line of <lubricant conformity=>, 0 when not given */
    double force_peak;   /* N, the largest |digging force| of the cycles read so far */
    const xmlNode *force_node; /* its <digging-force>, and its field for messages */
    char force_field[256];
    int light_measured;  /* HDF5 histories opened light, for a piece (sl_dutycycle_load_light) */
} loader_t;

/* Errors and notes: "FILE:LINE: error: <field>: <problem>" (line of node). */
int dcx_fail(loader_t *ld, const xmlNode *node, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 3, 4)))
#endif
    ;
void dcx_warn(loader_t *ld, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 2, 3)))
#endif
    ;
void dcx_note_default(loader_t *ld, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 2, 3)))
#endif
    ;

/* dcx_note_default as an sl_note_fn (ctx: the loader), for the domains' defaults; and the
 * same into a duty cycle (ctx: the sl_dutycycle_t), for a catalogue's */
void dcx_note(void *ctx, const char *text);
void dcx_note_into(void *ctx, const char *text);

/* SL_EINTERNAL when a warning or a default did not fit its cap (n_unsaid): a case whose
 * report could not say what it assumed is not computed */
int dcx_check_said(const sl_dutycycle_t *dc, sl_diag_t *diag);

/* libxml2's structured error callback: records the first error into ld's diagnostic. */
#if LIBXML_VERSION >= 21200
void dcx_xml_error(void *ctx, const xmlError *err);
#else
void dcx_xml_error(void *ctx, xmlErrorPtr err);
#endif

int dcx_is_element(const xmlNode *n, const char *name);
const xmlNode *dcx_child(const xmlNode *parent, const char *name);
size_t dcx_count_children(const xmlNode *parent, const char *name);
/* Attribute `name` copied whole into buf (left untouched when absent; *present, when not
 * NULL, tells which).  A value that does not fit in size - 1 bytes is refused with a message
 * naming field@name and the limit: never truncated. */
int dcx_attr_string(loader_t *ld, const xmlNode *node, const char *field, const char *name,
                    char *buf, size_t size, int *present);

/* Numbers: the whole token, C locale, finite; field names the quantity in messages. */
int dcx_parse_number(loader_t *ld, const xmlNode *node, const char *field, const char *text, double *out);
int dcx_attr_number(loader_t *ld, const xmlNode *node, const char *field, const char *name,
                    double *out, int *present);
int dcx_attr_required(loader_t *ld, const xmlNode *node, const char *field, const char *name, double *out);
int dcx_text_numbers(loader_t *ld, const xmlNode *node, const char *field, double **out, size_t *count);

/* A field table: the numeric attributes of one element, read in the table's order into the
 * doubles of one struct and scaled to SI by the element's unit attributes. */
typedef enum {
    DCX_PLAIN,    /* no unit (a ratio, a count, a friction coefficient) */
    DCX_LENGTH,   /* scaled by the element's length unit */
    DCX_FORCE,    /* by its force unit */
    DCX_MPA,      /* a stress in MPa */
    DCX_N_SCALES
} dcx_scale_t;

typedef struct {
    const char *name;  /* the attribute */
    size_t offset;     /* of its double in the struct read into (offsetof) */
    int required;      /* 1: the schema requires it (a guard kept, as dcx_attr_required) */
    dcx_scale_t scale;
} dcx_field_t;

/* Read table[0 .. n-1] from node into the struct at base, each value times scale[its kind] (the
 * struct's double untouched when the attribute is absent); field prefixes the messages; bit k of
 * *given (when not NULL) set for each field k given (n <= 32). */
int dcx_read_fields(loader_t *ld, const xmlNode *node, const char *field, const dcx_field_t *table, size_t n,
                    const double scale[DCX_N_SCALES], void *base, unsigned long *given);
/* 1 when the attribute name of table is among the given of dcx_read_fields */
int dcx_field_given(const dcx_field_t *table, size_t n, unsigned long given, const char *name);

/* A value's range as the readers refuse it: "<field><name>: must be <allowed>, got <v>". */
typedef struct {
    const char *name;     /* the attribute */
    double lo, hi;
    int lo_open, hi_open; /* 1: the end itself is outside the range */
    const char *allowed;  /* the range in the message's words: "in (0, 8760]", "within 1 ... 10" */
} dcx_range_t;

/* SL_OK when the finite value v lies in r, else the refusal naming field, the attribute and v */
int dcx_check_range(loader_t *ld, const xmlNode *node, const char *field, const dcx_range_t *r, double v);

/* The SI scale factor of the unit attribute `name`, a unit of kind (1 when absent). */
int dcx_attr_unit(loader_t *ld, const xmlNode *node, const char *field, const char *name, sl_unit_kind_t kind,
                  double *scale);

/* The file (a regular file, at most SL_DUTYCYCLE_MAX_BYTES), NUL-terminated, malloc'ed. */
int dcx_read_file(loader_t *ld, char **buf, size_t *len);

/* Refuse, before parsing: any encoding but UTF-8 (or ASCII) — a UTF-16/UTF-32 byte-order mark
 * or NUL pattern, EBCDIC, a declared encoding other than UTF-8/US-ASCII — then DOCTYPE and
 * ENTITY declarations and NUL bytes. */
int dcx_refuse_declarations(loader_t *ld, const char *buf, size_t len);

/* Validate against the compiled-in standards/dutycycle.xsd. */
int dcx_validate(loader_t *ld, xmlDoc *doc);

/* The one way from bytes to a document: dcx_read_text (dcx_refuse_declarations, then libxml2: no
 * network, no entity substitution, the declared encoding ignored; then the parsed document refused
 * if it has a DTD after all, internal or external subset), then dcx_validate_document.  *doc is
 * the caller's to free (xmlFreeDoc) on SL_OK, NULL otherwise. */
int dcx_parse(loader_t *ld, const char *buf, size_t len, xmlDoc **doc);
int dcx_read_text(loader_t *ld, const char *buf, size_t len, xmlDoc **doc);
/* dcx_validate with libxml2's errors recorded into ld meanwhile */
int dcx_validate_document(loader_t *ld, xmlDoc *doc);

/* dutycycle_sizing.c: the elements that size the bearing */
int dcx_read_structure(loader_t *ld, const xmlNode *node);
int dcx_read_bearings(loader_t *ld, const xmlNode *parent, sl_bearing_t **out, size_t *n);
int dcx_read_lubricant(loader_t *ld, const xmlNode *node);
int dcx_read_duty(loader_t *ld, const xmlNode *node);
/* dutycycle_raceway.c: the <raceway> of a bearing (node may be NULL: none), after its
 * <geometry>; the lubricant's old conformity attribute (given at node lubricant) against the
 * raceways of the file's bearings (the children of root), then of the catalogue's
 * (dc->bearing[first ...], after they are appended) */
int dcx_read_raceway(loader_t *ld, const xmlNode *node, sl_bearing_t *b);
/* the <structure> of a <raceway> (dutycycle_structure.c): b->has_structure, b->structure */
int dcx_read_ring_structure(loader_t *ld, const xmlNode *raceway, sl_bearing_t *b);
int dcx_check_conformity(loader_t *ld, const xmlNode *lubricant, const xmlNode *root);
int dcx_check_catalogue_conformity(loader_t *ld, size_t first);
/* the index of the body named name in mc, -1 when there is none (dutycycle.c) */
int dcx_body_index(const sl_machine_t *mc, const char *name);

/* dutycycle_measured.c: <measured> of cycle cy (its file read and checked) into m */
int dcx_read_measured(loader_t *ld, const xmlNode *node, sl_cycle_t *cy, sl_measured_t *m);
/* a position vector: 3 components or length + angle (dutycycle.c) */
int dcx_read_vector(loader_t *ld, const xmlNode *node, const char *field, double out[3]);
/* dutycycle_soil.c: a phase's <dig> (its <soil>, terrain, width, model) into ph->dig, the cut
 * checked at the phase's samples (the phase's n_joints laws read) */
int dcx_read_dig(loader_t *ld, const xmlNode *node, const char *field, sl_phase_t *ph, size_t n_joints);
/* dutycycle_hydraulics.c: the cylinders on the bodies' joints and the undercarriage */
int dcx_read_hydraulics(loader_t *ld, const xmlNode *machine);

/* dutycycle_plausible.c: v (SI, the unit of standards/plausibility.csv for quantity) against
 * the table: refused (SL_EINVAL naming field, the likely unit and attr="unit" to write; attr
 * may be NULL) or warned about, as the table's row says */
int dcx_plausible(loader_t *ld, const xmlNode *node, const char *field, const char *quantity, double v,
                  const char *attr);
/* the largest |value| of law at the samples of phase ph that the loader checks */
double dcx_law_peak(const sl_law_t *law, const sl_phase_t *ph);
/* the largest |value| a law states (a rest-to-rest's ends, a table's values, a polynomial's
 * constant term), not where its motion goes */
double dcx_law_stated_peak(const sl_law_t *law);
/* the platform's and the machine's masses (after the bodies and the undercarriage); the
 * digging forces' peak against the machine's weight (after the cycles) */
int dcx_check_machine_plausible(loader_t *ld, const xmlNode *machine);
int dcx_check_cycles_plausible(loader_t *ld);

/* dutycycle_cases.c: the title block, load cases and load spectra; and their release */
int dcx_read_document(loader_t *ld, const xmlNode *node);
int dcx_read_loadcases(loader_t *ld, const xmlNode *root);
int dcx_read_spectra(loader_t *ld, const xmlNode *root);
void dcx_clear_cases(sl_dutycycle_t *dc);
/* the candidates of dc's catalogue join the bearings named in the file */
int dcx_append_catalogue(sl_dutycycle_t *dc, const sl_catalogue_t *held, sl_diag_t *diag);

#endif
