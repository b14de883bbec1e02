/* SPDX-License-Identifier: Apache-2.0 */
/* dutycycle.h — reading and validating a duty-cycle XML file into plain structs.
 *
 * The file must be UTF-8 (or ASCII): every other encoding is refused before parsing.  It is
 * parsed by libxml2 without network access, without a DOCTYPE (refused), and
 * validated against the schema standards/dutycycle.xsd (compiled into the program) before
 * anything is read; then the checks a schema cannot make (unit axes, positive masses,
 * physically possible inertia tensors, phases that join up, laws that cover their phase)
 * run.  Every error names the file, the line and the field.  Values are converted to SI.
 */
#ifndef SL_DUTYCYCLE_H
#define SL_DUTYCYCLE_H

#include <stddef.h>

#include "bearing.h"
#include "fatigue.h"
#include "lubrication.h"
#include "measured.h"
#include "motion.h"
#include "ringload.h"
#include "status.h"

#define SL_DUTYCYCLE_MAX_BYTES (64L * 1024 * 1024) /* larger inputs are refused; exactly this is allowed */
/* Samples in all cycles together (each cycle: its phases' steps + 1).  `run` streams every
 * cycle in memory independent of its length (analysis.h), so the bound is time: about 0.7 us
 * of one core a sample with the 8 candidates of the sample catalogue (make bench: run_1e8),
 * 1e9 samples are some twelve minutes.  A case beyond this is refused at load (so `validate`
 * refuses it too). */
#define SL_DUTYCYCLE_MAX_SAMPLES 1000000000UL
#define SL_DUTYCYCLE_LAW_CHECKS 4097UL /* samples of a phase at which the loader checks each law's range */
/* Physical ranges a real machine never leaves; a value outside is refused at load with the file,
 * the line and the quantity, so that no finite input overflows in the kernel. */
#define SL_DUTYCYCLE_MAX_MASS 1e7          /* kg, a body or a payload */
#define SL_DUTYCYCLE_MAX_LENGTH 1e3        /* m, a component of a position vector */
#define SL_DUTYCYCLE_MAX_INERTIA 1e13      /* kg·m², a component (1e7 kg at 1e3 m) */
#define SL_DUTYCYCLE_MAX_GRAVITY 100.0     /* m/s², a component of gravity */
#define SL_DUTYCYCLE_MAX_ANGLE 1e6         /* rad, a joint angle at any sample (and a geometric angle) */
#define SL_DUTYCYCLE_MAX_RATE 1e4          /* rad/s, a joint rate at any sample */
#define SL_DUTYCYCLE_MAX_ACCELERATION 1e6  /* rad/s², a joint acceleration at any sample */
#define SL_DUTYCYCLE_MAX_FORCE 1e9         /* N, the digging force at any sample */
#define SL_DUTYCYCLE_MAX_DURATION 86400.0  /* s, a phase (a day) */
#define SL_DUTYCYCLE_MAX_TARGET_HOURS 1e6  /* h, the target life (114 years of 8760 h) */
#define SL_DUTYCYCLE_MAX_WARNINGS 32
#define SL_DUTYCYCLE_MAX_LOADCASES 64       /* <load-case> elements (the XSD's maxOccurs) */
#define SL_DUTYCYCLE_WARNING_TEXT 512 /* bytes of one warning: three names of 63 characters fit */

/* A structural detail of the ring: stress = factor * signal, S-N curve of its category. */
typedef struct {
    char name[64];
    char signal[16];            /* a ring-load signal: Fa, Fr, M, lambda1..5 */
    double stress_factor;       /* MPa per SI unit of the signal (N or N m) */
    char category[64];          /* "FAMILY:FAT" as given */
    sl_sn_curve_t curve;
} sl_detail_t;

/* The report's title block (<document>): texts, "" when not given. */
typedef struct {
    char project[128], number[128], revision[128];
    char prepared[128], checked[128], approved[128];
    char date[16];              /* YYYY-MM-DD */
} sl_document_t;

/* A load case beside the working cycles: a ring load given (SL_LOADCASE_LOADS) or the static
 * pose of the machine whose ring load the kernel gives with no motion (SL_LOADCASE_POSE). */
typedef enum { SL_LOADCASE_LOADS = 0, SL_LOADCASE_POSE } sl_loadcase_kind_t;

typedef struct {
    char name[64];
    char purpose[128];          /* in words, "" when not given */
    double fstat;               /* the static safety it requires of raceway and bolts */
    sl_loadcase_kind_t kind;
    double fa, fr, m;           /* LOADS: N, N, N m; Fa signed (+ pressing down), Fr, M >= 0 */
    double moment_angle;        /* LOADS: rad, from Fr's direction to the side M presses down */
    double *q;                  /* POSE: n_bodies joint angles, rad, owned */
    int payload;                /* POSE: index of the payload carried, -1 none */
    double tool_force;          /* POSE: N at the tool point, in the digging force's direction */
    double mass_factor;         /* POSE: on every body and the payload */
    double payload_factor;      /* POSE: on the payload alone */
} sl_loadcase_t;

/* A row of a load spectrum: a load level with its speed and share of time, or revolutions. */
typedef struct {
    double fa, fr, m;           /* N, N, N m (Fa signed) */
    double revolutions_per_hour;/* per operating hour of the spectrum: speed 60 share, or given */
    double time_share;          /* of the spectrum's time, 0..1; 0 when given as revolutions */
} sl_spectrum_row_t;

typedef struct {
    char name[64];
    size_t n_rows;
    sl_spectrum_row_t *row;     /* owned */
} sl_spectrum_t;

/* One working cycle or load spectrum in the duty profile. */
typedef struct {
    size_t cycle;               /* index into the cycles, or (size_t)-1: then it is a spectrum's use */
    size_t spectrum;            /* with cycle (size_t)-1: index into the spectra (else unused) */
    double share;               /* of operating time, 0..1 */
    double cycles_per_hour;     /* a cycle's; 0 for a spectrum */
} sl_use_t;

#define SL_DUTY_MAX_USES 64 /* <use> elements of <duty> (the XSD's maxOccurs, tests/test_bounds.py) */

/* The basis of the life verdict (duty@life-basis). */
typedef enum {
    SL_LIFE_RATING = 0,         /* ISO 281 rating life L10 / L1m with a1, no a_ISO (makers' practice) */
    SL_LIFE_SERVICE_CURVE,      /* the maker's service-life curve with the load factor fL */
    SL_LIFE_ISO281              /* Lnm = a1 a_ISO L10 (chosen explicitly) */
} sl_life_basis_t;

typedef struct {
    int present;
    sl_life_basis_t life_basis;
    double life_factor;         /* fL of the service-life curve (0: not given) */
    double hours_per_year;
    double target_hours;        /* target life, operating hours */
    double reliability;         /* percent */
    double application_factor;  /* required static safety */
    int dg03_oscillations;      /* oscillations by the DG03 capacity correction, else kinematic */
    double full_rotations_per_hour; /* periodic full rotations (360 deg or more) of the upper carriage per
                                   operating hour the operator performs beside the cycles, as the bearing
                                   maker requires against small oscillations (0: none stated) */
    size_t n_uses;
    sl_use_t use[SL_DUTY_MAX_USES];
} sl_duty_t;

/* A hydraulic cylinder on a body's joint (<cylinder>, dutycycle_hydraulics.c; its force and
 * pressures: analysis/hydraulics.h). */
#define SL_DUTYCYCLE_MAX_CYLINDERS 16
typedef struct {
    char name[64];
    size_t body;                /* the body i whose joint it drives */
    double parent_pin[3];       /* m, from O_i-1 in body i-1's axes (the first body: from O* in Oxyz) */
    double child_pin[3];        /* m, from O_i in body i's axes */
    double bore, rod;           /* m, piston and rod diameters (rod < bore) */
    double relief_pressure;     /* Pa, of both ports */
    unsigned count;             /* cylinders side by side on the same pins, sharing the force, >= 1 */
    double min_length, max_length; /* m, pin to pin at the stroke's ends; both 0: not given */
} sl_cylinder_t;

/* a lever arm below this (m) is a dead centre: no finite force drives the joint there */
#define SL_CYLINDER_DEAD_CENTRE 1e-6

/* The cylinder arithmetic (input/dutycycle_hydraulics.c; its users: analysis/hydraulics.h, the
 * stall of a digging phase). */
/* Piston area pi D^2 / 4 and annulus area pi (D^2 - d^2) / 4 of one cylinder, m^2. */
double sl_cylinder_piston_area(const sl_cylinder_t *cy);
double sl_cylinder_annulus_area(const sl_cylinder_t *cy);

/* Pin-to-pin length L (m) of cylinder cy of machine mc at its joint's angle q (rad), and
 * dL/dq (m/rad, analytic: d/dq (A b) = e x (A b)). */
void sl_cylinder_geometry(const sl_machine_t *mc, const sl_cylinder_t *cy, double q, double *length,
                          double *dl_dq);

/* The force of the cylinders together (N, push > 0) that gives the drive torque joint_force
 * (N m) at the rate dl_dq: SL_OK, or SL_EINVAL at a dead centre (|dL/dq| below
 * SL_CYLINDER_DEAD_CENTRE). */
int sl_cylinder_force(double dl_dq, double joint_force, double *force);

/* The largest push (> 0) and pull (< 0) force of the cylinders together at relief pressure. */
void sl_cylinder_force_limits(const sl_cylinder_t *cy, double *push, double *pull);


/* The undercarriage V0 and the support polygon it tips over (<undercarriage>). */
#define SL_DUTYCYCLE_MAX_SUPPORT 16
typedef struct {
    int present;
    double mass;                /* kg */
    double centre[3];           /* m, its centre of mass from O*, Oxyz */
    size_t n_corners;           /* 3 .. SL_DUTYCYCLE_MAX_SUPPORT */
    double corner[SL_DUTYCYCLE_MAX_SUPPORT][3]; /* m, from O*, Oxyz, counterclockwise seen from above */
} sl_undercarriage_t;

/* The stability margin about edge k (from corner k to k + 1) of the support polygon, N m:
 * -e . M_E, with M_E the moment about the edge's first corner of the ring load lambda[5] (the
 * upper carriage's on the undercarriage, paper eqs. 11-14) and of the undercarriage's own
 * weight, the edge taken horizontal; the machine stands while every margin is >= 0 (its users:
 * study/envelope.h, the stall of a digging phase). */
double sl_undercarriage_tip_margin(const sl_machine_t *mc, const sl_undercarriage_t *u, size_t k,
                                   const double lambda[5]);

/* the XSD's maxOccurs, each here once (tests/test_bounds.py compares them with the schema) */
#define SL_DUTYCYCLE_MAX_DETAILS 32 /* <detail> elements of <structure> */
#define SL_DUTYCYCLE_MAX_BODIES 64  /* <body> elements of <machine>, and the joints of a phase or a pose */
#define SL_DUTYCYCLE_MAX_CYCLES 64  /* <cycle> elements */
#define SL_DUTYCYCLE_MAX_PHASES 1000 /* <phase> elements of a <cycle> */
#define SL_DUTYCYCLE_MAX_NOTES 32

typedef struct {
    char name[64];
    char path[SL_PATH_MAX];         /* the whole path as given (the output guard compares it) */
    unsigned char sha256[32];       /* of the input file, for the report's document control */
    sl_machine_t machine;
    size_t n_cycles;
    sl_cycle_t *cycle;              /* owned */
    size_t n_warnings;
    char warning[SL_DUTYCYCLE_MAX_WARNINGS][SL_DUTYCYCLE_WARNING_TEXT]; /* what was accepted but deserves a note (three names of 63 fit) */
    size_t n_defaults;
    char defaults[SL_DUTYCYCLE_MAX_NOTES][160];   /* every default that was used */
    size_t n_unsaid;                              /* warnings and defaults beyond their caps: the load fails */
    size_t n_details;
    sl_detail_t detail[SL_DUTYCYCLE_MAX_DETAILS];
    size_t n_bearings;
    sl_bearing_t *bearing;          /* given in the file, or read from the catalogue; owned */
    char catalogue[SL_PATH_MAX];    /* path of the candidates' catalogue, "" if none */
    int has_lubricant;
    sl_lubricant_t lubricant;
    sl_duty_t duty;
    int has_document;
    sl_document_t document;
    size_t n_loadcases;
    sl_loadcase_t *loadcase;        /* owned */
    size_t n_spectra;
    sl_spectrum_t *spectrum;        /* owned */
    sl_measured_t *measured;        /* per cycle (n_cycles), owned: measured[c].present for a
                                       cycle read from a file (measured.h) */
    size_t n_cylinders;
    sl_cylinder_t cylinder[SL_DUTYCYCLE_MAX_CYLINDERS]; /* in the order of the bodies */
    sl_undercarriage_t undercarriage;
} sl_dutycycle_t;

/* Read, validate and convert path into dc (zeroed first).  On failure dc is left empty and
 * diag names file, line and field.  Returns SL_OK, SL_EINVAL or SL_EIO.  Only UTF-8 (or
 * ASCII) files are read; a path of SL_PATH_MAX bytes or more is refused. */
int sl_dutycycle_load(const char *path, sl_dutycycle_t *dc, sl_diag_t *diag);

/* The load of a piece run (`run --piece=I/N`): the same, but a measured history (HDF5 or CSV) is
 * opened light (measured.h sl_measured_open_light: its rows are neither scanned nor hashed,
 * the piece checks its own and `merge` loads the case whole), and the slewing angle's range
 * over the file (the slew-excursion warning) is not taken. */
int sl_dutycycle_load_light(const char *path, sl_dutycycle_t *dc, sl_diag_t *diag);

/* The same from a buffer of len bytes; name stands for the file in messages. */
int sl_dutycycle_load_buffer(const char *buf, size_t len, const char *name, sl_dutycycle_t *dc,
                             sl_diag_t *diag);

/* A catalogue read once (sl_catalogue_read): the path it was read from, its bearings and the defaults
 * they got.  A design study holds its case's, so that its variants do not read the file again. */
typedef struct {
    char path[SL_PATH_MAX];
    sl_bearing_t *bearing;
    size_t n;
    size_t n_defaults;
    char (*defaults)[160];
} sl_catalogue_t;

/* sl_dutycycle_load_buffer with a catalogue held (may be NULL): when the case's catalogue resolves to
 * held->path the case takes held's bearings and defaults (read then, not now), else it reads its own. */
int sl_dutycycle_load_buffer_with(const char *buf, size_t len, const char *name, const sl_catalogue_t *held,
                                  sl_dutycycle_t *dc, sl_diag_t *diag);

/* A case's text parsed as sl_dutycycle_load_buffer parses it (the size limit, UTF-8 only, no DTD or
 * entity, well-formed; also refused: an error libxml2 recovered from) but not validated: *doc
 * (libxml2's xmlDoc) for sl_dutycycle_load_document, the caller's to free (xmlFreeDoc); NULL on
 * failure.  A design study parses its case once so. */
struct _xmlDoc;
int sl_dutycycle_parse(const char *buf, size_t len, const char *name, struct _xmlDoc **doc, sl_diag_t *diag);

/* A document of sl_dutycycle_parse (values may have been written into it since) validated and
 * converted as sl_dutycycle_load_buffer_with does after its parse; doc is left as it is.  dc->sha256
 * stays zero: no bytes were read. */
int sl_dutycycle_load_document(struct _xmlDoc *doc, const char *name, const sl_catalogue_t *held,
                               sl_dutycycle_t *dc, sl_diag_t *diag);

/* The cycle that stands for the duty on single-cycle pages and tables: the first cycle of the
 * duty profile, else the first cycle. */
size_t sl_dutycycle_main_cycle(const sl_dutycycle_t *dc);

/* Release what dc owns.  NULL is a no-op. */
void sl_dutycycle_clear(sl_dutycycle_t *dc);

/* Read a catalogue of candidate bearings (root <catalogue>, same schema) into a malloc'ed
 * array.  Every bearing is checked (sl_bearing_check); a catalogue without one is refused, and
 * so is a source attribute longer than source_size - 1 bytes.  Every default a bearing of the
 * catalogue gets (sl_bearing_complete) is handed to note (may be NULL) with ctx. */
int sl_catalogue_load(const char *path, sl_bearing_t **bearings, size_t *n, char *source,
                      size_t source_size, sl_note_fn note, void *ctx, sl_diag_t *diag);

/* sl_catalogue_load into cat (zeroed first; released by sl_catalogue_free, also after a failure). */
int sl_catalogue_read(const char *path, sl_catalogue_t *cat, sl_diag_t *diag);
void sl_catalogue_free(sl_catalogue_t *cat);

/* The schema text compiled into the program (standards/dutycycle.xsd). */
const char *sl_dutycycle_schema(void);

#endif
