/* SPDX-License-Identifier: Apache-2.0 */
/* ringload.c — Kane's equations with undetermined multipliers for the ring load.
 *
 * Implements Salinic et al., "Contribution of the determination of the load on suspension
 * ring of the underframe of the hydraulic excavator" (the paper), generalised to N bodies,
 * arbitrary joint axes and 3-D vectors:
 *   kinematics in body frames, eqs. (1)-(6): Rodrigues matrices A_k^r, omega_i, eps_i, a_Ci;
 *   applied forces, eqs. (7), (8), (17)-(19): gravity, digging force F_W at K and its moment;
 *   ring load, eqs. (11)-(14): lambda_r = sum_p (F_p - m_p a_Cp) . b^V_p,r
 *                                  + (M_p - I_Cp eps_p - omega_p x I_Cp omega_p) . b^w_p,r.
 * With b^V_p,1..3 = A_0p^T e_x,y,z, b^w_p,4..5 = A_0p^T e_x,y and b^V_p,4..5 = e x r_O*Cp
 * (eq. 13), the projections equal the inertial components of the resultant force and of its
 * moment about O*: lambda = sum_p A_0p (f_p, n_p), with f_p, n_p the body-frame resultant
 * of applied minus inertia forces of body p and its moment about O*.  The sum is evaluated
 * from the last body inwards, A_01 (f_1 + A_12 (f_2 + ...)), which is eq. (11) term by term
 * without forming A_0p; the partial sums are those of bodies p..N, which give the joint
 * forces: Kane's generalised forces for u_i = q'_i with the sign of a drive,
 * Q_i = -e_i . (moment about O_i of bodies i..N).
 * Rotations about a body axis (x, y or z, the usual case) are applied in closed form.
 * Invariant: the workspace is sized at creation; sl_ringload_eval never allocates.
 */
#include "ringload.h"
#include "ringload_internal.h"
#include "signals.h"
#include "soil.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static void cross(const double a[3], const double b[3], double out[3])
{
    double x = a[1] * b[2] - a[2] * b[1];
    double y = a[2] * b[0] - a[0] * b[2];
    double z = a[0] * b[1] - a[1] * b[0];
    out[0] = x; out[1] = y; out[2] = z;
}

static void mat_vec(const double m[9], const double v[3], double out[3])
{
    double x = m[0] * v[0] + m[1] * v[1] + m[2] * v[2];
    double y = m[3] * v[0] + m[4] * v[1] + m[5] * v[2];
    double z = m[6] * v[0] + m[7] * v[1] + m[8] * v[2];
    out[0] = x; out[1] = y; out[2] = z;
}

static void mat_t_vec(const double m[9], const double v[3], double out[3])
{
    double x = m[0] * v[0] + m[3] * v[1] + m[6] * v[2];
    double y = m[1] * v[0] + m[4] * v[1] + m[7] * v[2];
    double z = m[2] * v[0] + m[5] * v[1] + m[8] * v[2];
    out[0] = x; out[1] = y; out[2] = z;
}

static void mat_mul(const double a[9], const double b[9], double out[9])
{
    for (int r = 0; r < 3; r++)
        for (int c = 0; c < 3; c++)
            out[3 * r + c] = a[3 * r] * b[c] + a[3 * r + 1] * b[3 + c] + a[3 * r + 2] * b[6 + c];
}

/* sin q and cos q together: Cody-Waite reduction by pi/2 and the minimax polynomials of
 * fdlibm's __kernel_sin / __kernel_cos (Sun Microsystems, k_sin.c, k_cos.c) on |r| <= pi/4,
 * within 1 ulp of libm for |q| < 1e5 (tests/test_ringload.c); libm beyond.  Branch-free in
 * the quadrant, as joint angles of random samples make that branch unpredictable. */
static inline void sincos_of(double q, double *s, double *c)
{
    if (!(fabs(q) < 1e5)) {
        *s = sin(q);
        *c = cos(q);
        return;
    }
    const double two_over_pi = 0.63661977236758134308;
    const double pio2_hi = 1.57079632673412561417e+00, pio2_lo = 6.07710050650619224932e-11;
    double k = (q * two_over_pi + 6755399441055744.0) - 6755399441055744.0; /* round(q 2/pi) */
    long j = (long)k;
    double r = (q - k * pio2_hi) - k * pio2_lo, z = r * r;
    double sr = r + r * z * (-1.66666666666666324348e-01 + z * (8.33333333332248946124e-03 +
                z * (-1.98412698298579493134e-04 + z * (2.75573137070700676789e-06 +
                z * (-2.50507602534068634195e-08 + z * 1.58969099521155010221e-10)))));
    double cr = 1.0 - 0.5 * z + z * z * (4.16666666666666019037e-02 + z * (-1.38888888888741095749e-03 +
                z * (2.48015872894767294178e-05 + z * (-2.75573143513906633035e-07 +
                z * (2.08757232129817482790e-09 + z * -1.13596475577881948265e-11)))));
    int swap = (int)(j & 1);                    /* quadrant j: sin(r + j pi/2) */
    *s = (double)(1 - (j & 2)) * (swap ? cr : sr);
    *c = (double)(1 - ((j + 1) & 2)) * (swap ? sr : cr);
}

void sl_machine_clear(sl_machine_t *machine)
{
    if (!machine)
        return;
    free(machine->body);
    free(machine->payload);
    free(machine->payload_body);
    memset(machine, 0, sizeof *machine);
}

sl_ringload_t *sl_ringload_new(const sl_machine_t *machine, sl_diag_t *diag)
{
    if (!machine || machine->n_bodies == 0) {
        sl_diag_set(diag, SL_EINVAL, NULL, 0, "machine: at least one body is needed");
        return NULL;
    }
    size_t n = machine->n_bodies, B = SL_RINGLOAD_BATCH;
    size_t doubles = n * SL_LANE_SCRATCH_PER_BODY + (4 * n + 6) * B + 4 * n;
    size_t bytes = (doubles * sizeof(double) + 63) / 64 * 64; /* aligned_alloc: a multiple */
    sl_ringload_t *w = calloc(1, sizeof *w);
    if (w && n < ((size_t)-1) / sizeof(double) / (SL_LANE_SCRATCH_PER_BODY + 4 * B + 4)) {
        w->body = calloc(n, sizeof *w->body);
        w->lanes = aligned_alloc(64, bytes);
    }
    if (!w || !w->body || !w->lanes) {
        if (w) {
            free(w->body);
            free(w->lanes);
        }
        free(w);
        sl_diag_set(diag, SL_ENOMEM, NULL, 0, "ring-load workspace: out of memory");
        return NULL;
    }
    memset(w->lanes, 0, bytes);
    w->pad = w->lanes + n * SL_LANE_SCRATCH_PER_BODY;
    w->one = w->pad + (4 * n + 6) * B;
    w->machine = machine;
    w->n = n;
    for (size_t i = 0; i < w->n; i++) {
        const double *e = machine->body[i].axis;
        double s[9] = {0.0, -e[2], e[1], e[2], 0.0, -e[0], -e[1], e[0], 0.0};
        memcpy(w->body[i].skew, s, sizeof s);
        mat_mul(s, s, w->body[i].skew2);
        w->body[i].kind = e[0] == 1.0 && e[1] == 0.0 && e[2] == 0.0   ? AXIS_X
                          : e[0] == 0.0 && e[1] == 1.0 && e[2] == 0.0 ? AXIS_Y
                          : e[0] == 0.0 && e[1] == 0.0 && e[2] == 1.0 ? AXIS_Z
                                                                      : AXIS_GENERAL;
    }
    double a = machine->delta + machine->bottom_angle;
    w->fw_dir[0] = 0.0;
    w->fw_dir[1] = -cos(a); /* paper eq. (7) */
    w->fw_dir[2] = sin(a);
    return w;
}

void sl_ringload_free(sl_ringload_t *w)
{
    if (!w)
        return;
    free(w->body);
    free(w->lanes);
    free(w);
}

/* Inertia force and moment of a rigid mass attached to the current body: adds
 * m (g - a_P) to f and -(I eps + w x I w) + r_P x m (g - a_P) to n (moment about O*). */
static void add_rigid_mass(double mass, const double inertia[9], const double offset[3],
                           const double r_origin[3], const double a_origin[3],
                           const double omega[3], const double eps[3], const double g[3],
                           double f[3], double n[3])
{
    double t1[3], t2[3], a[3], fi[3], r[3], h[3];
    cross(eps, offset, t1);          /* eps x l_C */
    cross(omega, offset, t2);
    cross(omega, t2, t2);            /* omega x (omega x l_C) */
    for (int k = 0; k < 3; k++) {    /* paper eq. (5): a_C = a_O + eps x l_C + w x (w x l_C) */
        a[k] = a_origin[k] + t1[k] + t2[k];
        fi[k] = mass * (g[k] - a[k]); /* applied gravity minus inertia force, eq. (11) */
        r[k] = r_origin[k] + offset[k];
        f[k] += fi[k];
    }
    mat_vec(inertia, omega, t1);     /* I w */
    cross(omega, t1, h);             /* w x I w */
    mat_vec(inertia, eps, t2);       /* I eps */
    cross(r, fi, t1);                /* r_O*C x (F - m a) */
    for (int k = 0; k < 3; k++)
        n[k] += t1[k] - t2[k] - h[k]; /* eq. (11), inertia torque term */
}

/* out = A v or A^T v (transpose != 0) for the Rodrigues matrix of a joint, paper eq. (1):
 * A = I + (1 - cos q) e~^2 + e~ sin q.  out may be v. */
static inline void rotate(const body_work_t *bw, int transpose, const double v[3], double out[3])
{
    double s = transpose ? -bw->s : bw->s, c = bw->c;
    double x = v[0], y = v[1], z = v[2];
    switch (bw->kind) {
    case AXIS_X: out[0] = x; out[1] = c * y - s * z; out[2] = s * y + c * z; return;
    case AXIS_Y: out[0] = c * x + s * z; out[1] = y; out[2] = -s * x + c * z; return;
    case AXIS_Z: out[0] = c * x - s * y; out[1] = s * x + c * y; out[2] = z; return;
    case AXIS_GENERAL:
    default:
        if (transpose)
            mat_t_vec(bw->A, v, out);
        else
            mat_vec(bw->A, v, out);
        return;
    }
}

/* one sample with the digging force fw along dir (the last body's axes) */
static void eval_sample(sl_ringload_t *w, const double *q, const double *qd, const double *qdd,
                        double fw, const double dir[3], const sl_payload_t *pl, int pl_body, double lambda[5],
                        double *joint_force)
{
    const sl_machine_t *mc = w->machine;
    double omega[3] = {0}, eps[3] = {0}, a_o[3] = {0}; /* of body i-1 at O_i, frame i-1 */
    double r_o[3];                                    /* O* O_i, frame i-1 */
    double lever[3] = {0};                            /* l_i-1, frame i-1 */
    double g[3];                                      /* gravity, frame i-1 */
    memcpy(r_o, mc->ring_to_slew_axis, sizeof r_o);   /* eq. (14): O* O1 */
    memcpy(g, mc->gravity, sizeof g);

    for (size_t i = 0; i < w->n; i++) { /* outward: kinematics, eqs. (1)-(6) */
        const sl_body_t *b = &mc->body[i];
        body_work_t *bw = &w->body[i];
        double t[3], u[3];
        sincos_of(q[i], &bw->s, &bw->c);
        if (bw->kind == AXIS_GENERAL)
            for (int k = 0; k < 9; k++) /* paper eq. (1) */
                bw->A[k] = (k % 4 == 0 ? 1.0 : 0.0) + (1.0 - bw->c) * bw->skew2[k] + bw->s * bw->skew[k];

        /* point O_i: r = A^T (r + l_i-1); a_O = A^T (a_O + eps x l + w x (w x l)) */
        for (int k = 0; k < 3; k++) t[k] = r_o[k] + lever[k];
        rotate(bw, 1, t, r_o);
        cross(eps, lever, t);
        cross(omega, lever, u);
        cross(omega, u, u);
        for (int k = 0; k < 3; k++) t[k] = a_o[k] + t[k] + u[k];
        rotate(bw, 1, t, a_o);

        /* eq. (2): w_i = A^T w_i-1 + q' e;  eq. (3): eps_i = A^T eps_i-1 + q'' e + q' (A^T w_i-1) x e */
        double w_prev[3];
        rotate(bw, 1, omega, w_prev);
        rotate(bw, 1, eps, eps);
        cross(w_prev, b->axis, t);
        for (int k = 0; k < 3; k++) {
            omega[k] = w_prev[k] + qd[i] * b->axis[k];
            eps[k] += qdd[i] * b->axis[k] + qd[i] * t[k];
        }

        /* applied forces, eq. (17): gravity in body components A_0i^T g */
        rotate(bw, 1, g, g);
        double f[3] = {0}, n[3] = {0};
        add_rigid_mass(b->mass, b->inertia, b->centre, r_o, a_o, omega, eps, g, f, n);
        if (pl && pl_body == (int)i) {
            add_rigid_mass(pl->mass, pl->inertia, pl->centre, r_o, a_o, omega, eps, g, f, n);
        }
        if (i + 1 == w->n && fw != 0.0) {
            double F[3], rk[3];
            for (int k = 0; k < 3; k++) {   /* eq. (7) digging force at K; eq. (8) its moment */
                F[k] = fw * dir[k];
                rk[k] = r_o[k] + mc->tool[k];
                f[k] += F[k];
            }
            cross(rk, F, t);
            for (int k = 0; k < 3; k++) n[k] += t[k];
        }
        memcpy(bw->force, f, sizeof f);
        memcpy(bw->moment, n, sizeof n);
        memcpy(bw->origin, r_o, sizeof r_o);
        memcpy(lever, b->next_joint, sizeof lever);
    }

    /* inward: eq. (11) as A_01 (f_1 + A_12 (f_2 + ...)); partial sums give Q_i */
    double sf[3] = {0}, sn[3] = {0}, t[3];
    for (size_t i = w->n; i-- > 0;) {
        const body_work_t *bw = &w->body[i];
        const double *e = mc->body[i].axis;
        for (int k = 0; k < 3; k++) {   /* bodies i..N in frame i */
            sf[k] += bw->force[k];
            sn[k] += bw->moment[k];
        }
        if (joint_force) {
            cross(bw->origin, sf, t);     /* moment about O_i = moment about O* - O*O_i x F */
            joint_force[i] = -(e[0] * (sn[0] - t[0]) + e[1] * (sn[1] - t[1]) + e[2] * (sn[2] - t[2]));
        }
        rotate(bw, 0, sf, sf);            /* to frame i-1 */
        rotate(bw, 0, sn, sn);
    }
    lambda[0] = sf[0];
    lambda[1] = sf[1];
    lambda[2] = sf[2];
    lambda[3] = sn[0];
    lambda[4] = sn[1];
}

void sl_ringload_eval(sl_ringload_t *w, const double *q, const double *qd, const double *qdd,
                      double fw, int payload, double lambda[5], double *joint_force)
{
    const sl_machine_t *mc = w->machine;
    eval_sample(w, q, qd, qdd, fw, w->fw_dir, payload >= 0 ? &mc->payload[payload] : NULL,
                payload >= 0 ? mc->payload_body[payload] : -1, lambda, joint_force);
}

void sl_ringload_eval_force(sl_ringload_t *w, const double *q, const double *qd, const double *qdd,
                            const double force[3], int payload, double lambda[5], double *joint_force)
{
    const sl_machine_t *mc = w->machine;
    sl_ringload_eval_load(w, q, qd, qdd, force, payload >= 0 ? &mc->payload[payload] : NULL,
                          payload >= 0 ? mc->payload_body[payload] : -1, lambda, joint_force);
}

void sl_ringload_eval_load(sl_ringload_t *w, const double *q, const double *qd, const double *qdd,
                           const double force[3], const sl_payload_t *load, int load_body, double lambda[5],
                           double *joint_force)
{
    double fw = sqrt(force[0] * force[0] + force[1] * force[1] + force[2] * force[2]), dir[3] = {0};
    for (int k = 0; k < 3 && fw > 0.0; k++)
        dir[k] = force[k] / fw;
    eval_sample(w, q, qd, qdd, fw, dir, load, load_body, lambda, joint_force);
}

/* The instruction set of the batches: -1 until the first batch (or sl_ringload_set_isa)
 * chooses one. */
static _Atomic int isa_in_use = -1;

int sl_ringload_set_isa(sl_isa_t isa)
{
    if (!sl_isa_supported(isa))
        return SL_EINVAL;
    isa_in_use = (int)isa;
    return SL_OK;
}

sl_isa_t sl_ringload_isa(void)
{
    int isa = isa_in_use;
    if (isa >= 0)
        return (sl_isa_t)isa;
    isa = (int)sl_isa_default(SL_ISA_AVX512);
    isa_in_use = isa;
    return (sl_isa_t)isa;
}

/* lane l of a batch's q, qd, qdd (rows of SL_RINGLOAD_BATCH) into one sample's q1, qd1, qdd1 */
static void lane_take(size_t n, size_t l, const double *q, const double *qd, const double *qdd, double *q1,
                      double *qd1, double *qdd1)
{
    const size_t B = SL_RINGLOAD_BATCH;
    for (size_t i = 0; i < n; i++) {
        q1[i] = q[i * B + l];
        qd1[i] = qd[i * B + l];
        qdd1[i] = qdd[i * B + l];
    }
}

/* one sample's five lambdas and its joint forces Q1 (NULL: none) into lane l of the batch */
static void lane_put(size_t n, size_t l, const double *lam, const double *Q1, double *lambda, double *joint_force)
{
    const size_t B = SL_RINGLOAD_BATCH;
    for (int r = 0; r < 5; r++)
        lambda[r * B + l] = lam[r];
    for (size_t i = 0; Q1 && i < n; i++)
        joint_force[i * B + l] = Q1[i];
}

/* the scalar path: sl_ringload_eval on each sample of the batch */
static void eval_batch_scalar(sl_ringload_t *w, size_t count, const double *q, const double *qd,
                              const double *qdd, const double *fw, const int *payload,
                              double *lambda, double *joint_force)
{
    const size_t n = w->n;
    double *q1 = w->one, *qd1 = q1 + n, *qdd1 = qd1 + n, *Q1 = qdd1 + n, lam[5];
    for (size_t l = 0; l < count; l++) {
        lane_take(n, l, q, qd, qdd, q1, qd1, qdd1);
        sl_ringload_eval(w, q1, qd1, qdd1, fw[l], payload[l], lam, joint_force ? Q1 : NULL);
        lane_put(n, l, lam, joint_force ? Q1 : NULL, lambda, joint_force);
    }
}

void sl_ringload_eval_batch(sl_ringload_t *w, size_t count, const double *q, const double *qd,
                            const double *qdd, const double *fw, const int *payload,
                            double *lambda, double *joint_force)
{
    const size_t B = SL_RINGLOAD_BATCH, n = w->n;
    sl_isa_t isa = sl_ringload_isa();
    if (count > B)
        count = B;
    if (isa == SL_ISA_SCALAR || count == 0) {
        eval_batch_scalar(w, count, q, qd, qdd, fw, payload, lambda, joint_force);
        return;
    }
#if defined(__x86_64__)
    size_t width = isa == SL_ISA_AVX512 ? 8 : 4;
    double *lam = lambda, *jf = joint_force;
    if (count % width != 0) { /* a short batch: every lane set, lane 0 repeated, then copied back */
        double *pq = w->pad, *pqd = pq + n * B, *pqdd = pqd + n * B, *pfw = pqdd + n * B;
        lam = pfw + B;
        jf = joint_force ? lam + 5 * B : NULL;
        for (size_t l = 0; l < B; l++) {
            size_t from = l < count ? l : 0;
            for (size_t i = 0; i < n; i++) {
                pq[i * B + l] = q[i * B + from];
                pqd[i * B + l] = qd[i * B + from];
                pqdd[i * B + l] = qdd[i * B + from];
            }
            pfw[l] = fw[from];
            w->pad_payload[l] = payload[from];
        }
        q = pq; qd = pqd; qdd = pqdd; fw = pfw; payload = w->pad_payload;
    }
    if (isa == SL_ISA_AVX512)
        sl_ringload_lanes_avx512(w, q, qd, qdd, fw, payload, lam, jf);
    else
        for (size_t base = 0; base < count; base += 4)
            sl_ringload_lanes_avx2(w, q + base, qd + base, qdd + base, fw + base, payload + base,
                                   lam + base, jf ? jf + base : NULL);
    if (lam != lambda) {
        for (int r = 0; r < 5; r++)
            memcpy(lambda + r * B, lam + r * B, count * sizeof *lambda);
        for (size_t i = 0; joint_force && i < n; i++)
            memcpy(joint_force + i * B, jf + i * B, count * sizeof *joint_force);
    }
#endif
}

/* the Rodrigues matrix of a joint, paper eq. (1): A = I + (1 - cos q) e~^2 + e~ sin q */
static void joint_rotation(const double e[3], double q, double a[9])
{
    double s[9] = {0.0, -e[2], e[1], e[2], 0.0, -e[0], -e[1], e[0], 0.0}, s2[9];
    mat_mul(s, s, s2);
    for (int k = 0; k < 9; k++)
        a[k] = (k % 4 == 0 ? 1.0 : 0.0) + (1.0 - cos(q)) * s2[k] + sin(q) * s[k];
}

/* p = O_f + R^T (p - O_f): a point as seen from body f turned back to q_f = 0 about its joint */
static void to_frame(const double r[9], const double of[3], double p[3])
{
    double d[3] = {p[0] - of[0], p[1] - of[1], p[2] - of[2]}, t[3];
    mat_t_vec(r, d, t);
    for (int k = 0; k < 3; k++) p[k] = of[k] + t[k];
}

void sl_ringload_pose(const sl_machine_t *mc, const double *q, size_t frame, double (*joint)[3],
                      double (*centre)[3], double tool[3])
{
    double r[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1}, o[3], t[3], a[9], rf[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1}, of[3] = {0};
    memcpy(o, mc->ring_to_slew_axis, sizeof o);             /* O* O1, paper eq. (14) */
    for (size_t i = 0; i < mc->n_bodies; i++) {
        const sl_body_t *b = &mc->body[i];
        joint_rotation(b->axis, q[i], a);
        double ri[9];
        mat_mul(r, a, ri);                                   /* R_0i = R_0,i-1 A_i */
        memcpy(r, ri, sizeof r);
        if (i == frame) {
            memcpy(rf, r, sizeof rf);
            memcpy(of, o, sizeof of);
        }
        if (joint)
            memcpy(joint[i], o, sizeof o);
        if (centre) {
            mat_vec(r, b->centre, t);
            for (int k = 0; k < 3; k++) centre[i][k] = o[k] + t[k];
        }
        const double *next = i + 1 < mc->n_bodies ? b->next_joint : mc->tool;
        mat_vec(r, next, t);
        for (int k = 0; k < 3; k++) o[k] += t[k];            /* O_i+1 = O_i + R_0i l_i (K for the last) */
    }
    if (tool)
        memcpy(tool, o, sizeof o);
    if (frame >= mc->n_bodies)
        return;
    for (size_t i = 0; i < mc->n_bodies; i++) {             /* into the chosen body's frame */
        if (joint) to_frame(rf, of, joint[i]);
        if (centre) to_frame(rf, of, centre[i]);
    }
    if (tool) to_frame(rf, of, tool);
}

/* K and the last body's axes as seen from the upper carriage without its slew (frame 0 of
 * sl_ringload_pose): tool = O* K, rot = the last body's axes in frame 0 (columns). */
static void tool_frame0(const sl_machine_t *mc, const double *q, double tool[3], double rot[9])
{
    double r[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1}, o[3], t[3], a[9], r1[9], o1[3], ri[9];
    memcpy(o, mc->ring_to_slew_axis, sizeof o);             /* O* O1, paper eq. (14) */
    for (size_t i = 0; i < mc->n_bodies; i++) {
        const sl_body_t *b = &mc->body[i];
        joint_rotation(b->axis, q[i], a);
        mat_mul(r, a, ri);                                   /* R_0i = R_0,i-1 A_i, paper eq. (1) */
        memcpy(r, ri, sizeof r);
        if (i == 0) {
            memcpy(r1, r, sizeof r1);
            memcpy(o1, o, sizeof o1);
        }
        mat_vec(r, i + 1 < mc->n_bodies ? b->next_joint : mc->tool, t);
        for (int k = 0; k < 3; k++) o[k] += t[k];            /* O_i+1 = O_i + R_0i l_i (K for the last) */
    }
    to_frame(r1, o1, o);
    memcpy(tool, o, sizeof o);
    for (int c = 0; c < 3; c++) {                            /* R_01^T R_0N, column by column */
        double col[3] = {r[c], r[3 + c], r[6 + c]}, u[3];
        mat_t_vec(r1, col, u);
        rot[c] = u[0]; rot[3 + c] = u[1]; rot[6 + c] = u[2];
    }
}

double sl_ringload_force_delta(const sl_machine_t *mc, const double force[3])
{
    double d = atan2(force[2], -force[1]) - mc->bottom_angle; /* paper eq. (7) solved for delta */
    return atan2(sin(d), cos(d));
}

void sl_ringload_bottom_direction(const sl_machine_t *mc, double edge[2])
{
    edge[0] = -cos(mc->bottom_angle); /* paper Fig. 4: the bottom at theta_b to eta; the heel toward O4 and C4 */
    edge[1] = sin(mc->bottom_angle);
}

int sl_ringload_dig_force(const sl_machine_t *mc, const struct sl_dig *dig, const double *q, const double *qd,
                          double force[3], sl_dig_state_t *state)
{
    size_t n = mc->n_bodies;
    double k0[3], rot[9], kp[3], km[3], rp[9], qp[64], qm[64];
    const double h = 1e-5; /* s: K's velocity as the central difference of its path along q' */
    if (n > 64)
        return SL_EINVAL;
    for (size_t i = 0; i < n; i++) {
        qp[i] = q[i] + h * qd[i];
        qm[i] = q[i] - h * qd[i];
    }
    tool_frame0(mc, q, k0, rot);
    tool_frame0(mc, qp, kp, rp);
    tool_frame0(mc, qm, km, rp);
    double edge_body[3] = {0.0, 0.0, 0.0}, edge[3];
    sl_ringload_bottom_direction(mc, edge_body + 1);
    mat_vec(rot, edge_body, edge);
    double tip[2] = {k0[1], k0[2]}, vel[2] = {(kp[1] - km[1]) / (2.0 * h), (kp[2] - km[2]) / (2.0 * h)};
    double e2 = hypot(edge[1], edge[2]);
    double edge2[2] = {e2 > 0.0 ? edge[1] / e2 : 1.0, e2 > 0.0 ? edge[2] / e2 : 0.0};
    int st = sl_soil_dig(dig, tip, vel, edge2, state);
    if (st != SL_OK)
        return st;
    double f0[3] = {0.0, state->fw[0], state->fw[1]};         /* in the boom plane (eta, zeta) of frame 0 */
    mat_t_vec(rot, f0, force);                                /* into the last body's axes */
    return SL_OK;
}

int sl_ringload_dig_fill(const sl_machine_t *mc, const sl_phase_t *ph, size_t n_joints, sl_dig_t *dig)
{
    double q[64], qd[64], force[3], rate_prev = 0.0;
    if (n_joints > 64 || dig->payload < 0 || (size_t)dig->payload >= mc->n_payloads || !(dig->capacity > 0.0) ||
        !(dig->swell >= 1.0))
        return SL_EINVAL;
    double *fill = malloc((ph->n_steps + 1) * sizeof *fill);
    if (!fill)
        return SL_ENOMEM;
    double cap = dig->capacity / dig->swell;       /* the heaped (loose) capacity in place */
    dig->full_time = NAN;
    for (size_t k = 0; k <= ph->n_steps; k++) {
        double t = sl_phase_joints(ph, n_joints, k, q, qd, NULL);
        sl_dig_state_t state;
        if (sl_ringload_dig_force(mc, dig, q, qd, force, &state) != SL_OK) {
            free(fill);
            return SL_EINVAL;
        }
        double rate = sl_soil_cut_rate(dig, &state);
        if (k == 0) {
            fill[0] = 0.0;
        } else if (fill[k - 1] >= cap) {
            fill[k] = cap;
        } else {
            double dt = t - (double)(k - 1) * ph->step;
            fill[k] = fill[k - 1] + 0.5 * (rate_prev + rate) * dt; /* the trapezoid rule */
            if (fill[k] >= cap) {                                 /* full inside this step */
                dig->full_time = (double)(k - 1) * ph->step + dt * (cap - fill[k - 1]) / (fill[k] - fill[k - 1]);
                fill[k] = cap;
            }
        }
        rate_prev = rate;
    }
    free(dig->fill);
    dig->fill = fill;
    dig->n_fill = ph->n_steps + 1;
    return SL_OK;
}

int sl_ringload_dig_load(const sl_machine_t *mc, const sl_dig_t *dig, size_t k, sl_payload_t *load)
{
    const sl_payload_t *pl = &mc->payload[dig->payload];
    double cap = dig->capacity / dig->swell, v = dig->fill[k < dig->n_fill ? k : dig->n_fill - 1];
    double f = v / cap, m = dig->soil.density * v;  /* the in-place volume times the in-place density */
    memset(load, 0, sizeof *load);
    snprintf(load->name, sizeof load->name, "%s", pl->name);
    load->mass = m;
    for (int j = 0; j < 3; j++)               /* from K (the first soil at the edge) to the full centre */
        load->centre[j] = mc->tool[j] + f * (pl->centre[j] - mc->tool[j]);
    for (int j = 0; j < 9; j++)               /* the full payload's inertia in proportion to the mass */
        load->inertia[j] = pl->mass > 0.0 ? pl->inertia[j] * m / pl->mass : 0.0;
    return v >= cap;
}

void sl_ringload_bearing_loads(const double lambda[5], double *fa, double *fr, double *m)
{
    *fa = -lambda[2];                   /* README: positive when pressing down */
    *fr = hypot(lambda[0], lambda[1]);
    *m = hypot(lambda[3], lambda[4]);
}

/* 1 when every number of a sample is finite: x * 0 is 0 for a finite x and NaN otherwise,
 * so one sum tests them all without overflowing */
static int sample_is_finite(const sl_ringload_sample_t *s, size_t n)
{
    double z = s->info.t * 0.0 + s->info.fw * 0.0 + s->fa * 0.0 + s->fr * 0.0 + s->m * 0.0;
    for (int r = 0; r < 5; r++)
        z += s->lambda[r] * 0.0;
    for (size_t j = 0; j < n; j++)
        z += s->q[j] * 0.0 + s->qd[j] * 0.0 + s->qdd[j] * 0.0 + s->joint_force[j] * 0.0;
    return z == 0.0;
}

/* the soil's force on lane l of a batch (rows of SL_RINGLOAD_BATCH), in the last body's axes, and
 * the load the bucket carries there (the growing cut, or the phase's payload) */
static int dig_lane(sl_ringload_t *w, const sl_cycle_t *cycle, size_t phase, const sl_sample_info_t *info,
                    const double *qb, const double *qdb, size_t l, double force[3], sl_payload_t *load,
                    const sl_payload_t **load_ptr, int *load_body, sl_diag_t *diag)
{
    const size_t B = SL_RINGLOAD_BATCH, n = w->n;
    const sl_phase_t *ph = &cycle->phase[phase];
    const sl_machine_t *mc = w->machine;
    double *q = w->one, *qd = q + n;
    sl_dig_state_t state;
    for (size_t i = 0; i < n; i++) {
        q[i] = qb[i * B + l];
        qd[i] = qdb[i * B + l];
    }
    if (sl_ringload_dig_force(mc, ph->dig, q, qd, force, &state) != SL_OK)
        return sl_diag_set(diag, SL_EINVAL, NULL, 0, "cycle '%s', phase '%s': the soil model has no failure wedge "
                           "at this cut (check the soil's friction angles)", cycle->name, ph->name);
    *load_ptr = ph->payload >= 0 ? &mc->payload[ph->payload] : NULL;
    *load_body = ph->payload >= 0 ? mc->payload_body[ph->payload] : -1;
    double u = (info->t - ph->start) / ph->step;
    size_t k = u <= 0.0 ? 0 : (size_t)llround(u);          /* the sample of the phase */
    if (ph->dig->n_fill > 0) {
        if (sl_ringload_dig_load(mc, ph->dig, k < ph->dig->n_fill ? k : ph->dig->n_fill - 1, load))
            force[0] = force[1] = force[2] = 0.0; /* full: the bucket cuts no more */
        *load_ptr = load;
        *load_body = mc->payload_body[ph->dig->payload];
    }
    if (ph->dig->n_scale > 0) {
        double f = ph->dig->scale[k < ph->dig->n_scale ? k : ph->dig->n_scale - 1];
        for (int j = 0; j < 3; j++)
            force[j] *= f;                        /* the machine's limit: the stall */
    }
    return SL_OK;
}

/* a batch with digging samples: each sample by the scalar kernel (bit-identical to the lanes),
 * the soil's force (lanes with dig) in its own direction, the others along the tool's */
static void eval_batch_digging(sl_ringload_t *w, size_t count, const double *q, const double *qd,
                               const double *qdd, const double *fw, const int *dig, double (*force)[3],
                               const int *payload, const sl_payload_t *const *load, const int *load_body,
                               double *lambda, double *joint_force)
{
    const size_t n = w->n;
    double *q1 = w->one, *qd1 = q1 + n, *qdd1 = qd1 + n, *Q1 = qdd1 + n, lam[5];
    for (size_t l = 0; l < count; l++) {
        lane_take(n, l, q, qd, qdd, q1, qd1, qdd1);
        if (dig[l])
            sl_ringload_eval_load(w, q1, qd1, qdd1, force[l], load[l], load_body[l], lam, Q1);
        else
            sl_ringload_eval(w, q1, qd1, qdd1, fw[l], payload[l], lam, Q1);
        lane_put(n, l, lam, Q1, lambda, joint_force);
    }
}

int sl_ringload_run(sl_ringload_t *w, const sl_cycle_t *cycle, sl_ringload_sink_t sink,
                    void *ctx, sl_diag_t *diag)
{
    return sl_ringload_run_range(w, cycle, 0, (size_t)-1, sink, ctx, diag);
}

int sl_ringload_run_range(sl_ringload_t *w, const sl_cycle_t *cycle, size_t k0, size_t k1,
                          sl_ringload_sink_t sink, void *ctx, sl_diag_t *diag)
{
    if (cycle->n_joints != w->n)
        return sl_diag_set(diag, SL_EINVAL, NULL, 0, "cycle '%s' has %zu joints, the machine %zu bodies",
                           cycle->name, cycle->n_joints, w->n);
    const size_t B = SL_RINGLOAD_BATCH, n = w->n;
    double *buf = malloc((8 * n + 5) * B * sizeof *buf); /* q, qd, qdd, Q, lambda rows; one sample */
    if (!buf)
        return sl_diag_set(diag, SL_ENOMEM, NULL, 0, "ring-load run: out of memory");
    double *qb = buf, *qdb = qb + n * B, *qddb = qdb + n * B, *Qb = qddb + n * B, *lb = Qb + n * B;
    double *q = lb + 5 * B, *qd = q + n, *qdd = qd + n, *Q = qdd + n;
    double fw[SL_RINGLOAD_BATCH], force[SL_RINGLOAD_BATCH][3];
    int payload[SL_RINGLOAD_BATCH], dig[SL_RINGLOAD_BATCH], load_body[SL_RINGLOAD_BATCH];
    sl_payload_t loads[SL_RINGLOAD_BATCH];
    const sl_payload_t *load[SL_RINGLOAD_BATCH];
    sl_sample_info_t info[SL_RINGLOAD_BATCH];
    sl_cycle_cursor_t cursor;
    sl_cycle_cursor_seek(cycle, &cursor, k0);
    int st = SL_OK;
    size_t k = k0, count;
    sl_ringload_sample_t s = {.q = q, .qd = qd, .qdd = qdd, .joint_force = Q};
    while (st == SL_OK && k < k1 && (count = sl_cycle_sample_batch(cycle, &cursor, k1 - k < B ? k1 - k : B, qb, qdb,
                                                                     qddb, info)) > 0) {
        int digs = 0;
        for (size_t l = 0; l < count && st == SL_OK; l++) {
            fw[l] = info[l].fw;
            payload[l] = cycle->phase[info[l].phase].payload;
            dig[l] = cycle->phase[info[l].phase].dig != NULL;
            if (dig[l]) {
                st = dig_lane(w, cycle, info[l].phase, &info[l], qb, qdb, l, force[l], &loads[l], &load[l],
                              &load_body[l], diag);
                info[l].fw = fw[l] = sqrt(force[l][0] * force[l][0] + force[l][1] * force[l][1] + force[l][2] * force[l][2]);
                digs = 1;
            }
        }
        if (st != SL_OK)
            break;
        if (digs)
            eval_batch_digging(w, count, qb, qdb, qddb, fw, dig, force, payload, load, load_body, lb, Qb);
        else
            sl_ringload_eval_batch(w, count, qb, qdb, qddb, fw, payload, lb, Qb);
        for (size_t l = 0; l < count && st == SL_OK; l++, k++) {
            s.info = info[l];
            for (size_t j = 0; j < n; j++) {
                q[j] = qb[j * B + l];
                qd[j] = qdb[j * B + l];
                qdd[j] = qddb[j * B + l];
                Q[j] = Qb[j * B + l];
            }
            for (int r = 0; r < 5; r++)
                s.lambda[r] = lb[r * B + l];
            sl_ringload_bearing_loads(s.lambda, &s.fa, &s.fr, &s.m);
            s.index = k;
            if (!sample_is_finite(&s, n)) {
                st = sl_diag_set(diag, SL_EINVAL, NULL, 0, "cycle '%s', phase '%s', t = %.6g s: the motion or the ring "
                                 "load is not a finite number (an input outside the range of any machine: check the "
                                 "masses, lengths, inertias, motion laws and digging force of this phase)",
                                 cycle->name, cycle->phase[s.info.phase].name, s.info.t);
                break;
            }
            st = sink(ctx, &s);
            if (st != SL_OK && diag && diag->message[0] == '\0') /* a sink that says nothing */
                sl_diag_set(diag, st, NULL, 0, "cycle '%s', t = %.6g s: the sample could not be taken (%s)",
                            cycle->name, s.info.t, sl_strerror(st));
        }
    }
    free(buf);
    return st;
}

sl_ringload_history_t *sl_ringload_history_new(size_t n, size_t n_joints, sl_diag_t *diag)
{
    size_t columns = 10 + 4 * n_joints;
    if (n == 0 || n > ((size_t)-1) / sizeof(double) / (columns + 1)) {
        sl_diag_set(diag, SL_ENOMEM, NULL, 0, "ring-load history: %zu samples is too many", n);
        return NULL;
    }
    sl_ringload_history_t *h = calloc(1, sizeof *h);
    double *block = malloc(n * columns * sizeof *block);
    size_t *phase = malloc(n * sizeof *phase);
    if (!h || !block || !phase) {
        free(h); free(block); free(phase);
        sl_diag_set(diag, SL_ENOMEM, NULL, 0, "ring-load history: out of memory for %zu samples", n);
        return NULL;
    }
    h->n = n;
    h->n_joints = n_joints;
    h->t = block;
    h->fw = block + n;
    for (int r = 0; r < 5; r++)
        h->lambda[r] = block + (2 + (size_t)r) * n;
    h->fa = block + 7 * n;
    h->fr = block + 8 * n;
    h->m = block + 9 * n;
    h->q = block + 10 * n;
    h->qd = h->q + n_joints * n;
    h->qdd = h->qd + n_joints * n;
    h->joint_force = h->qdd + n_joints * n;
    h->phase = phase;
    return h;
}

void sl_ringload_history_free(sl_ringload_history_t *h)
{
    if (!h)
        return;
    free(h->t); /* the one block */
    free(h->phase);
    free(h);
}

int sl_ringload_history_sink(void *ctx, const sl_ringload_sample_t *s)
{
    sl_ringload_history_t *h = ctx;
    size_t k = s->index, n = h->n;
    if (k >= n)
        return SL_EINTERNAL;
    h->t[k] = s->info.t;
    h->fw[k] = s->info.fw;
    h->phase[k] = s->info.phase;
    for (int r = 0; r < 5; r++)
        h->lambda[r][k] = s->lambda[r];
    h->fa[k] = s->fa;
    h->fr[k] = s->fr;
    h->m[k] = s->m;
    for (size_t j = 0; j < h->n_joints; j++) {
        h->q[j * n + k] = s->q[j];
        h->qd[j * n + k] = s->qd[j];
        h->qdd[j * n + k] = s->qdd[j];
        h->joint_force[j * n + k] = s->joint_force[j];
    }
    return SL_OK;
}

sl_ringload_history_t *sl_ringload_history_compute(const sl_machine_t *machine,
                                                   const sl_cycle_t *cycle, sl_diag_t *diag)
{
    sl_ringload_t *w = sl_ringload_new(machine, diag);
    if (!w)
        return NULL;
    sl_ringload_history_t *h = sl_ringload_history_new(sl_cycle_sample_count(cycle),
                                                       machine->n_bodies, diag);
    if (h && sl_ringload_run(w, cycle, sl_ringload_history_sink, h, diag) != SL_OK) {
        sl_ringload_history_free(h);
        h = NULL;
    }
    sl_ringload_free(w);
    return h;
}

const double *sl_ringload_history_signal(const sl_ringload_history_t *h, const char *name)
{
    sl_signal_t s;
    if (!sl_signal_parse(name, &s)) /* the names of the one table, signals.c */
        return NULL;
    size_t joint = s.index * h->n; /* the joint signals are n_joints rows of n samples */
    int in_range = s.index < h->n_joints;
    switch (s.kind) {
    case SL_SIGNAL_T: return h->t;
    case SL_SIGNAL_FW: return h->fw;
    case SL_SIGNAL_LAMBDA: return h->lambda[s.index];
    case SL_SIGNAL_FA: return h->fa;
    case SL_SIGNAL_FR: return h->fr;
    case SL_SIGNAL_M: return h->m;
    case SL_SIGNAL_Q: return in_range ? h->q + joint : NULL;
    case SL_SIGNAL_QD: return in_range ? h->qd + joint : NULL;
    case SL_SIGNAL_QDD: return in_range ? h->qdd + joint : NULL;
    case SL_SIGNAL_JOINT_FORCE: return in_range ? h->joint_force + joint : NULL;
    }
    return NULL;
}

void sl_ringload_extremes(const double *v, size_t n, size_t *imin, size_t *imax)
{
    size_t lo = 0, hi = 0;
    for (size_t i = 1; i < n; i++) {
        if (v[i] < v[lo]) lo = i;
        if (v[i] > v[hi]) hi = i;
    }
    *imin = lo;
    *imax = hi;
}
