/* status.c — text for the core's error codes. */
#include <bagnold/status.h>

const char *bg_strerror(bg_status status)
{
    switch (status) {
    case BG_OK:         return "success";
    case BG_EINVAL:     return "invalid parameter";
    case BG_ENOMEM:     return "out of memory";
    case BG_EBOX:       return "box too small for the interaction range";
    case BG_EUNSTABLE:  return "integration unstable";
    case BG_EINTERRUPT: return "interrupted";
    case BG_EIO:        return "input/output error";
    case BG_EFORMAT:    return "malformed file";
    case BG_EEXIST:     return "would replace a finished run";
    }
    return "unknown error";
}
