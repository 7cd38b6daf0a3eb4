/* fileio.c -- unique temporary name, then rename; in place for targets a
 * rename would destroy (see fileio.h). */
#define _XOPEN_SOURCE 700
#include "fileio.h"

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/types.h>
#include <unistd.h>

static char *dup_str(cdt3_ctx *ctx, const char *s) {
  size_t n = strlen(s) + 1;
  char *t = core_malloc(ctx, n);
  if (t) memcpy(t, s, n);
  return t;
}

static void tmp_event(cdt3_ctx *ctx, const char *tmp, int created) {
  if (ctx->tmp_hook) ctx->tmp_hook(ctx->tmp_ud, tmp, created);
}

static void tmp_remove(cdt3_ctx *ctx, const char *tmp) {
  remove(tmp);
  tmp_event(ctx, tmp, 0);
}

/* Where the data for path goes (a symbolic link's target, else path itself),
 * and whether that target is replaced by a rename (*replace = 1: it is a
 * regular file or does not exist; its permission bits in *mode, -1 when
 * new). NULL when out of memory. */
static char *target_of(cdt3_ctx *ctx, const char *path, int *replace, int *mode) {
  struct stat sb;
  char *dest = NULL;
  if (lstat(path, &sb) == 0 && S_ISLNK(sb.st_mode)) {
    char *r = realpath(path, NULL); /* NULL for a dangling link: written through in place */
    if (r) {
      dest = dup_str(ctx, r);
      free(r);
    } else {
      dest = dup_str(ctx, path);
      if (dest) *replace = 0, *mode = -1;
      return dest;
    }
  } else {
    dest = dup_str(ctx, path);
  }
  if (!dest) return NULL;
  if (stat(dest, &sb) != 0) {
    *replace = 1, *mode = -1;
  } else {
    *replace = S_ISREG(sb.st_mode) != 0;
    *mode = (int)(sb.st_mode & 07777);
  }
  return dest;
}

/* Permission bits of a new file: 0666 minus the umask (read by setting it and
 * putting it back: there is no other portable way). */
static mode_t new_file_mode(void) {
  mode_t m = umask(0);
  umask(m);
  return (mode_t)(0666 & ~m);
}

/* Runs body on f and closes it (unless it is stdout); CDT3_OK, body's status,
 * or CDT3_EIO with the message naming path. */
static cdt3_status run_body(cdt3_ctx *ctx, const char *path, FILE *f, fileio_body_fn body,
                            void *arg) {
  int rc = body(f, arg);
  int werr = fflush(f) != 0 || ferror(f);
  int err = errno;
  if (f != stdout && fclose(f) != 0) werr = 1, err = errno;
  if (rc > 0 && rc <= CDT3_EIO) return (cdt3_status)rc; /* body set the message */
  if (rc || werr) return core_error(ctx, CDT3_EIO, "%s: write failed: %s", path, strerror(err));
  return CDT3_OK;
}

/* Writes path: in place (*tmp_out = NULL) or under a new temporary name
 * (*tmp_out, the caller renames it to *dest_out). *dest_out is where the
 * data belongs; both are the caller's (core_free). */
static cdt3_status write_member(cdt3_ctx *ctx, const char *path, fileio_body_fn body, void *arg,
                                char **dest_out, char **tmp_out) {
  *dest_out = *tmp_out = NULL;
  if (!strcmp(path, "-")) {
    *dest_out = dup_str(ctx, path);
    if (!*dest_out) return CDT3_ELIMIT;
    return run_body(ctx, "standard output", stdout, body, arg);
  }
  int replace = 1, mode = -1;
  char *dest = target_of(ctx, path, &replace, &mode);
  if (!dest) return CDT3_ELIMIT;
  *dest_out = dest;
  if (!replace) {
    FILE *f = fopen(dest, "wb");
    if (!f) return core_error(ctx, CDT3_EIO, "%s: cannot write: %s", path, strerror(errno));
    return run_body(ctx, path, f, body, arg);
  }
  static const char suffix[] = ".tmp-XXXXXX";
  size_t n = strlen(dest);
  char *tmp = core_malloc(ctx, n + sizeof suffix);
  if (!tmp) return CDT3_ELIMIT;
  memcpy(tmp, dest, n);
  memcpy(tmp + n, suffix, sizeof suffix);
  tmp_event(ctx, tmp, 2);
  int fd = mkstemp(tmp);
  if (fd < 0) {
    int err = errno;
    memcpy(tmp + n, suffix, sizeof suffix);
    tmp_event(ctx, tmp, 3);
    core_free(ctx, tmp);
    return core_error(ctx, CDT3_EIO, "%s: cannot write: %s", path, strerror(err));
  }
  tmp_event(ctx, tmp, 1);
  FILE *f = NULL;
  if (fchmod(fd, mode >= 0 ? (mode_t)mode : new_file_mode()) != 0 || !(f = fdopen(fd, "wb"))) {
    int err = errno;
    close(fd);
    tmp_remove(ctx, tmp);
    core_free(ctx, tmp);
    return core_error(ctx, CDT3_EIO, "%s: cannot write: %s", path, strerror(err));
  }
  cdt3_status st = run_body(ctx, path, f, body, arg);
  if (st) {
    tmp_remove(ctx, tmp);
    core_free(ctx, tmp);
    return st;
  }
  *tmp_out = tmp;
  return CDT3_OK;
}

/* Renames tmp onto dest (path names it in messages); tmp is removed on failure. */
static cdt3_status put_in_place(cdt3_ctx *ctx, const char *path, const char *tmp, const char *dest) {
  if (rename(tmp, dest) != 0) {
    int err = errno;
    tmp_remove(ctx, tmp);
    return core_error(ctx, CDT3_EIO, "%s: cannot rename into place: %s", path, strerror(err));
  }
  tmp_event(ctx, tmp, 0);
  return CDT3_OK;
}

cdt3_status fileio_write_atomic(cdt3_ctx *ctx, const char *path, fileio_body_fn body, void *arg) {
  char *dest, *tmp;
  cdt3_status st = write_member(ctx, path, body, arg, &dest, &tmp);
  if (!st && tmp) st = put_in_place(ctx, path, tmp, dest);
  core_free(ctx, dest);
  core_free(ctx, tmp);
  return st;
}

void fileio_group_init(fileio_group *g, cdt3_ctx *ctx) {
  memset(g, 0, sizeof *g);
  g->ctx = ctx;
}

cdt3_status fileio_group_add(fileio_group *g, const char *path, fileio_body_fn body, void *arg) {
  if (g->n == FILEIO_GROUP_MAX) {
    fileio_group_abort(g);
    return core_error(g->ctx, CDT3_EIO, "%s: too many files in one output group", path);
  }
  char *dest, *tmp;
  cdt3_status st = write_member(g->ctx, path, body, arg, &dest, &tmp);
  if (st) {
    core_free(g->ctx, dest);
    fileio_group_abort(g);
    return st;
  }
  g->path[g->n] = dest;
  g->tmp[g->n++] = tmp;
  return CDT3_OK;
}

cdt3_status fileio_group_commit(fileio_group *g) {
  cdt3_status st = CDT3_OK;
  for (size_t i = 0; i < g->n; i++) {
    if (g->tmp[i]) {
      if (!st)
        st = put_in_place(g->ctx, g->path[i], g->tmp[i], g->path[i]);
      else
        tmp_remove(g->ctx, g->tmp[i]);
    }
    core_free(g->ctx, g->tmp[i]);
    core_free(g->ctx, g->path[i]);
  }
  g->n = 0;
  return st;
}

void fileio_group_abort(fileio_group *g) {
  for (size_t i = 0; i < g->n; i++) {
    if (g->tmp[i]) tmp_remove(g->ctx, g->tmp[i]);
    core_free(g->ctx, g->tmp[i]);
    core_free(g->ctx, g->path[i]);
  }
  g->n = 0;
}
