/* stats.c -- the stats JSON (one schema for every algorithm; docs/formats.md). */
#include "core.h"
#include "fileio.h"

#include <stdio.h>
#include <string.h>

static void json_string(FILE *f, const char *s) {
  fputc('"', f);
  for (const unsigned char *p = (const unsigned char *)(s ? s : ""); *p; p++) {
    if (*p == '"' || *p == '\\')
      fprintf(f, "\\%c", *p);
    else if (*p < 0x20)
      fprintf(f, "\\u%04x", *p);
    else
      fputc(*p, f);
  }
  fputc('"', f);
}

static const char *status_name(cdt3_status st) {
  switch (st) {
  case CDT3_OK: return "ok";
  case CDT3_EFAIL: return "failed";
  case CDT3_EUSAGE: return "usage";
  case CDT3_EINPUT: return "bad_input";
  case CDT3_ELIMIT: return "limit";
  case CDT3_EIO: return "io";
  case CDT3_ECANCEL: return "cancelled";
  case CDT3_ENOMEM: return "out_of_memory";
  }
  return "unknown";
}

static int stats_body(FILE *f, void *arg);

typedef struct stats_job {
  const cdt3_stats *st;
  const char *input, *message;
  cdt3_algo algo;
  cdt3_status status;
} stats_job;

cdt3_status cdt3_stats_write_json(cdt3_ctx *ctx, const cdt3_stats *st, const char *path,
                                  const char *input, cdt3_algo algo, cdt3_status status,
                                  const char *message) {
  stats_job job = {st, input, message, algo, status};
  return fileio_write_atomic(ctx, path, stats_body, &job);
}

static int stats_body(FILE *f, void *arg) {
  const stats_job *j = arg;
  const cdt3_stats *s = j->st;
  fputs("{\n  \"input\": ", f);
  json_string(f, j->input);
  fprintf(f, ",\n  \"algo\": \"%s\",\n", j->algo == CDT3_ALGO_CLASSIC ? "classic" : "new");
  fprintf(f, "  \"points_in\": %llu,\n  \"points_out\": %llu,\n  \"tets\": %llu,\n",
          (unsigned long long)s->points_in, (unsigned long long)s->points_out,
          (unsigned long long)s->tets);
  fprintf(f, "  \"facets_in\": %llu,\n  \"facets_merged\": %llu,\n",
          (unsigned long long)s->facets_in, (unsigned long long)s->facets_merged);
  fprintf(f,
          "  \"steiner\": {\"total\": %llu, \"segment\": %llu, \"facet\": %llu, \"interior\": "
          "%llu},\n",
          (unsigned long long)s->steiner_total, (unsigned long long)s->steiner_segment,
          (unsigned long long)s->steiner_facet, (unsigned long long)s->steiner_interior);
  fprintf(f,
          "  \"time_s\": {\"read\": %.6f, \"prepare\": %.6f, \"delaunay\": %.6f, \"segments\": "
          "%.6f, \"facets\": %.6f, \"carve\": %.6f, \"write\": %.6f, \"total\": %.6f},\n",
          s->time_read, s->time_prepare, s->time_delaunay, s->time_segments, s->time_facets,
          s->time_carve, s->time_write, s->time_total);
  fprintf(f, "  \"peak_bytes\": %llu,\n  \"events\": {", (unsigned long long)s->peak_bytes);
  for (size_t i = 0; i < s->nevents; i++) {
    fputs(i ? ",\n    " : "\n    ", f);
    json_string(f, s->events[i].name);
    fprintf(f, ": %llu", (unsigned long long)s->events[i].value);
  }
  fputs(s->nevents ? "\n  },\n" : "},\n", f);
  fprintf(f, "  \"status\": \"%s\",\n  \"exit_code\": %d,\n  \"message\": ",
          status_name(j->status), cdt3_exit_code(j->status));
  json_string(f, j->message);
  fputs("\n}\n", f);
  return 0;
}
