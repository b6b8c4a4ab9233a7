/* status.h — error codes of the bagnold core.
 *
 * Every core function that can fail returns a bg_status; BG_OK is zero.
 * The core never prints and never exits: where a code alone is too terse,
 * the object concerned keeps a human-readable message (bg_system_error). */
#ifndef BG_STATUS_H
#define BG_STATUS_H

typedef enum bg_status {
    BG_OK = 0,
    BG_EINVAL,     /* a parameter is out of its range or not finite */
    BG_ENOMEM,     /* an allocation failed */
    BG_EBOX,       /* the box is too small for the interaction range */
    BG_EUNSTABLE,  /* the integration blew up (non-finite or runaway motion) */
    BG_EINTERRUPT, /* a caller's progress callback asked to stop */
    BG_EIO,        /* a file could not be read or written */
    BG_EFORMAT,    /* a file is not what it claims to be */
    BG_EEXIST      /* a finished run would be replaced */
} bg_status;

/* A static, one-line description of a status code. */
const char *bg_strerror(bg_status status);

#endif
