/* SPDX-License-Identifier: Apache-2.0 */
/* fuzz_state.c — libFuzzer target: the analysis-state reader of `slewlife merge` (state.h).
 * Any bytes as a state file of one case (the working-cycle case, its candidates without their
 * <raceway>, as a state holds them), read whole by sl_state_read and merged into a run; half
 * the inputs get a correct trailing SHA-256 of their body first, so that the fuzzer reaches
 * the records behind the checksum (a forged state with a valid digest must be refused by its
 * range checks, never crash, leak, hang or give a non-finite figure).
 * SLEWLIFE_FUZZ_CASE names the case (absolute; run.sh sets it).  With SLEWLIFE_FUZZ_STATE_SEED
 * set, the initialisation also writes a valid state of the whole case there (the seed corpus). */
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "dutycycle.h"
#include "run_state.h"
#include "sha256.h"
#include "state.h"

static sl_dutycycle_t dc;   /* the case, for the reads */
static char path[4096];
static const char *case_path;

static void strip_raceways(sl_dutycycle_t *d)
{
    for (size_t b = 0; b < d->n_bearings; b++)
        d->bearing[b].has_raceway = 0;
}

/* a valid state of the whole case at seed */
static void write_seed(const char *seed)
{
    sl_state_t s;
    sl_state_info_t info;
    sl_diag_t diag;
    memset(&info, 0, sizeof info);
    snprintf(info.case_path, sizeof info.case_path, "%s", dc.path);
    if (sl_sha256_file(dc.path, info.case_sha256, &diag) != SL_OK ||
        sl_state_input_digests(&dc, &info, &diag) != SL_OK || sl_state_begin(&s, &dc, &info, &diag) != SL_OK ||
        sl_state_compute(&s, NULL, 0, 1, &diag) != SL_OK)
        abort();
    FILE *f = fopen(seed, "wb");
    if (!f || sl_state_write(&s, f, seed, &diag) != SL_OK || fclose(f) != 0)
        abort();
    sl_state_clear(&s);
}

int LLVMFuzzerInitialize(int *argc, char ***argv)
{
    (void)argc;
    (void)argv;
    const char *c = getenv("SLEWLIFE_FUZZ_CASE");
    case_path = c ? c : "cases/excavator-working-cycle.xml";
    sl_diag_t diag;
    if (sl_dutycycle_load(case_path, &dc, &diag) != SL_OK) {
        fprintf(stderr, "fuzz_state: %s\n", diag.message);
        abort();
    }
    strip_raceways(&dc);
    const char *tmp = getenv("TMPDIR");
    snprintf(path, sizeof path, "%s/fuzz-%ld.state", tmp && tmp[0] ? tmp : "/tmp", (long)getpid());
    const char *seed = getenv("SLEWLIFE_FUZZ_STATE_SEED");
    if (seed && seed[0])
        write_seed(seed);
    return 0;
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    FILE *f = fopen(path, "wb");
    if (!f)
        abort();
    int fix = size > 36 && (data[size / 2] & 1); /* a correct digest over the body */
    if (size > 0 && fwrite(data, 1, fix ? size - 32 : size, f) != (fix ? size - 32 : size))
        abort();
    if (fix) {
        unsigned char digest[32];
        sl_sha256(data, size - 32, digest);
        fwrite(digest, 1, sizeof digest, f);
    }
    if (fclose(f) != 0)
        abort();
    sl_state_info_t info;
    sl_diag_t diag;
    sl_state_read_info(path, &info, &diag);
    sl_state_t s;
    sl_run_t run;
    memset(&run, 0, sizeof run);
    /* a state that reads is merged into a run of a case of its own, as `slewlife merge` does */
    sl_dutycycle_t dc;
    if (sl_dutycycle_load(case_path, &dc, &diag) != SL_OK)
        abort();
    strip_raceways(&dc);
    if (sl_run_take_case(&run, &dc, &diag) != SL_OK)
        abort();
    if (sl_state_read(path, run.dc, &s, &diag) == SL_OK) {
        const char *name = path;
        sl_run_merge_states(&run, &s, &name, 1, &diag);
    }
    sl_state_clear(&s);
    sl_run_clear(&run);
    return 0;
}
