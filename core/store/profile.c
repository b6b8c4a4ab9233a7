/* profile.c — a flow's profile and the system it ended in, in one file
 * (store.h: the profile file), as a run file holds a run and its state. */
#include <bagnold/store.h>

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>
#include "h5.h"

bg_status bg_profile_save(const char *path, const char *name, const bg_profile_table *t,
                          const bg_system *s, char *msg, size_t len)
{
    h5_ctx c = {path, msg, len, BG_OK};
    if (!h5_valid_name(&c, name))
        return c.status;
    if (t->layers == 0 || t->columns == 0) {
        h5_fail(&c, BG_EINVAL, "profile '%s' has no layers or no columns", name);
        return c.status;
    }
    char group[600];
    snprintf(group, sizeof group, "profiles/%s", name);
    hid_t old = -1;
    if (access(path, F_OK) == 0) {  /* add to what is there */
        old = h5_open(&c, path);
        if (c.status == BG_OK && h5_exists(old, group))
            h5_fail(&c, BG_EINVAL, "already holds a profile '%s' (choose another name)", name);
        char snapshot[600];  /* the profile's system is snapshot NAME: not another's */
        snprintf(snapshot, sizeof snapshot, "parameters/%s", name);
        if (c.status == BG_OK && h5_exists(old, snapshot))
            h5_fail(&c, BG_EINVAL, "already holds a snapshot '%s', which the profile's system "
                    "would replace (choose another name)", name);
    }
    char tmp[1100];
    hid_t f = h5_create(&c, path, tmp, sizeof tmp);
    if (old >= 0) {
        h5_copy_groups(&c, old, f, "profiles", name);
        h5_copy_groups(&c, old, f, "particles", name);
        h5_copy_groups(&c, old, f, "parameters", name);
        h5_close_file(old);
    }
    if (!h5_exists(f, "profiles"))
        h5_group_close(h5_group_create(&c, f, "profiles"));
    hid_t g = h5_group_create(&c, f, group);
    h5_attr_string(&c, g, "description",
                   "bagnold.profile: per layer across y, each quantity's mean over the samples "
                   "and its error (X_err); the system at its end is snapshot NAME");
    h5_attr_int(&c, g, "samples", t->samples);
    h5_attr_double(&c, g, "every", t->every);
    const hsize_t n = t->layers;
    for (size_t k = 0; k < t->columns && c.status == BG_OK; k++)
        if (h5_valid_name(&c, t->names[k]))
            h5_write(&c, g, t->names[k], H5T_NATIVE_DOUBLE, 1, &n, 0, t->values + k * t->layers);
    h5_group_close(g);
    h5_write_snapshot(&c, f, name, s);
    h5_commit(&c, f, tmp, path);
    return c.status;
}

void bg_profile_table_free(bg_profile_table *t)
{
    bg_names_free(t->names, t->columns);
    free(t->values);
    memset(t, 0, sizeof *t);
}

bg_status bg_profile_read(const char *path, const char *name, bg_profile_table *t, char *msg,
                          size_t len)
{
    h5_ctx c = {path, msg, len, BG_OK};
    memset(t, 0, sizeof *t);
    hid_t f = h5_open(&c, path);
    h5_names profiles = {0}, columns = {0};
    h5_list(&c, f, "profiles", &profiles);
    if (c.status == BG_OK && !name) {
        if (profiles.n == 0)
            h5_fail(&c, BG_EFORMAT, "holds no profile (no /profiles: a snapshot or run file?)");
        else if (profiles.n > 1) {
            char list[400] = "";
            for (size_t k = 0; k < profiles.n && strlen(list) + 64 < sizeof list; k++)
                snprintf(list + strlen(list), sizeof list - strlen(list), "%s%s", k ? ", " : "",
                         profiles.names[k]);
            h5_fail(&c, BG_EINVAL, "holds %zu profiles (%s): say which one", profiles.n, list);
        } else
            name = profiles.names[0];
    }
    char group[600];
    if (c.status == BG_OK && h5_valid_name(&c, name)) {
        snprintf(group, sizeof group, "profiles/%s", name);
        if (!h5_exists(f, group))
            h5_fail(&c, BG_EFORMAT, "holds no profile '%s' (group /%s is missing)", name, group);
    }
    hid_t g = c.status == BG_OK ? h5_group_open(&c, f, group) : -1;
    h5_list(&c, f, group, &columns);
    const hsize_t n = columns.n ? h5_length(&c, g, columns.names[0]) : 0;
    if (c.status == BG_OK && (columns.n == 0 || n == 0))
        h5_fail(&c, BG_EFORMAT, "profile '%s' has no columns or no layers", name);
    if (c.status == BG_OK && !(t->values = malloc(columns.n * n * sizeof *t->values)))
        h5_fail(&c, BG_ENOMEM, "out of memory for profile '%s'", name);
    for (size_t k = 0; k < columns.n && c.status == BG_OK; k++)
        h5_read(&c, g, columns.names[k], H5T_NATIVE_DOUBLE, 1, &n, t->values + k * n);
    if (c.status == BG_OK) {
        t->samples = h5_read_attr_int(&c, g, "samples");
        t->every = h5_read_attr_double(&c, g, "every");
    }
    if (g >= 0)
        h5_group_close(g);
    h5_close_file(f);
    bg_names_free(profiles.names, profiles.n);
    t->names = columns.names;
    t->columns = columns.n;
    t->layers = (size_t)n;
    if (c.status != BG_OK)
        bg_profile_table_free(t);
    return c.status;
}
