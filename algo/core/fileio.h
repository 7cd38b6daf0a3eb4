/* fileio.h -- all-or-nothing output files.
 *
 * A regular file (or a path that does not exist yet) is written under a
 * unique temporary name in the target's folder (mkstemp: PATH.tmp-XXXXXX,
 * the target's permission bits, or 0666 minus the umask for a new file) and
 * renamed over the target only when everything was written. A symbolic link
 * is followed: the file it names is replaced, the link stays. Anything else
 * (a device such as /dev/null, a FIFO, a terminal) cannot be replaced by a
 * rename without destroying it, so it is written in place; so is "-", which
 * means standard output. The context's temporary-file observer
 * (cdt3_ctx_set_tmpfile_hook) is told about every temporary file created and
 * retired, so that a program can remove them when it is interrupted. */
#ifndef CDT3_FILEIO_H
#define CDT3_FILEIO_H

#include "core.h"

#include <stdio.h>

/* body(f, arg) writes the content; nonzero from it aborts. The file appears at
 * path only on success (CDT3_OK); otherwise no temporary is left behind
 * (CDT3_EIO, or body's nonzero status when it is a cdt3_status). */
typedef int (*fileio_body_fn)(FILE *f, void *arg);
cdt3_status fileio_write_atomic(cdt3_ctx *ctx, const char *path, fileio_body_fn body, void *arg);

/* A group of files committed together: each member is written under its
 * temporary name (members written in place, see above, are written at once);
 * commit renames all of them, abort removes the temporaries. */
#define FILEIO_GROUP_MAX 16
typedef struct fileio_group {
  cdt3_ctx *ctx;
  size_t n;
  char *path[FILEIO_GROUP_MAX]; /* where each member goes (a link's target) */
  char *tmp[FILEIO_GROUP_MAX];  /* its temporary, NULL when written in place */
} fileio_group;

void fileio_group_init(fileio_group *g, cdt3_ctx *ctx);
/* Writes one member (on failure the group is aborted). */
cdt3_status fileio_group_add(fileio_group *g, const char *path, fileio_body_fn body, void *arg);
cdt3_status fileio_group_commit(fileio_group *g);
void fileio_group_abort(fileio_group *g);

#endif
