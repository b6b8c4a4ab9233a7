/* context.c — the run context's one instance, with the defaults a stock
 * lua5.4 requiring the module runs under (context.h). */
#include "context.h"

bg_run_context bg_context = {
    .jobs = 1,
    .shards = 1,
    .sharing = 1,
    .thermo_seconds = 60.0,
};
