/* renamed.c — the names that files of earlier versions wrote and that
 * are called otherwise now (store.h), which every reader of the store
 * (runs, states) takes as the new. */
#include <bagnold/store.h>

#include <string.h>

static const struct { const char *then, *now; } renamed[] = {
    {"discard", "discarded"},
    {"friction_kt", "friction_stiffness"},
};

const char *bg_store_name_now(const char *name)
{
    for (size_t k = 0; k < sizeof renamed / sizeof *renamed; k++)
        if (!strcmp(name, renamed[k].then))
            return renamed[k].now;
    return name;
}

const char *bg_store_name_then(const char *name)
{
    for (size_t k = 0; k < sizeof renamed / sizeof *renamed; k++)
        if (!strcmp(name, renamed[k].now))
            return renamed[k].then;
    return NULL;
}

