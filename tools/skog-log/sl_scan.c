/* The scan every command starts with: each record to its channel, its
 * type by fingerprint, decoded (bounded) when the type is known; issues
 * warned about, never fatal. */
#include <stdlib.h>
#include <string.h>

#include "sl_cmd.h"

void sl_warn_issue(sl_ctx *ctx, const sl_issue *is) {
  if (!ctx->err) return;
  if (is->kind == SL_ISSUE_TRUNCATED) {
    if (is->declared)
      fprintf(ctx->err,
              "skog-log: warning: %s: truncated final record at offset %zu: %zu of %zu bytes "
              "present; the records before it are kept\n",
              ctx->log_name, is->offset, is->bytes, is->declared);
    else
      fprintf(ctx->err,
              "skog-log: warning: %s: truncated final record at offset %zu: %zu bytes, header "
              "cut; the records before it are kept\n",
              ctx->log_name, is->offset, is->bytes);
  } else if (is->kind == SL_ISSUE_SKIPPED) {
    fprintf(ctx->err, "skog-log: warning: %s: skipped %zu bytes at offset %zu (%s)\n",
            ctx->log_name, is->bytes, is->offset, is->why);
  }
}

long sl_channel_find(sl_channels *tab, const sl_record *r) {
  int has_fp = r->data_len >= 8;
  int64_t fp = has_fp ? (int64_t)sl_be64(r->data) : 0;
  /* The previous record's channel first: a log mostly repeats a few. */
  for (size_t k = 0; k <= tab->n; k++) {
    size_t i = k == 0 ? tab->last : k - 1;
    if (i >= tab->n) continue;
    sl_channel *c = &tab->ch[i];
    if (c->has_fingerprint == has_fp && c->fingerprint == fp &&
        strlen(c->name) == r->channel_len && memcmp(c->name, r->channel, r->channel_len) == 0) {
      tab->last = i;
      return (long)i;
    }
  }
  return -1;
}

static sl_channel *channel_for(sl_ctx *ctx, sl_channels *tab, const sl_record *r) {
  long found = sl_channel_find(tab, r);
  if (found >= 0) return &tab->ch[found];
  int has_fp = r->data_len >= 8;
  int64_t fp = has_fp ? (int64_t)sl_be64(r->data) : 0;
  if (tab->n >= SL_MAX_CHANNELS) return NULL;
  if (tab->n == tab->cap) {
    size_t cap = tab->cap ? 2 * tab->cap : 16;
    sl_channel *ch = realloc(tab->ch, cap * sizeof *ch);
    if (!ch) return NULL;
    tab->ch = ch;
    tab->cap = cap;
  }
  sl_channel *c = &tab->ch[tab->n];
  memset(c, 0, sizeof *c);
  memcpy(c->name, r->channel, r->channel_len);
  c->name[r->channel_len] = 0;
  c->has_fingerprint = has_fp;
  c->fingerprint = fp;
  c->type = has_fp ? sl_registry_find(ctx->reg, fp) : NULL;
  c->sim_clock = c->type && c->type->utime_field >= 0;
  c->first_ts = r->timestamp;
  tab->last = tab->n++;
  return c;
}

static int push_time(sl_channel *c, int64_t t) {
  if (c->ntimes == c->cap) {
    size_t cap = c->cap ? 2 * c->cap : 256;
    int64_t *p = realloc(c->times, cap * sizeof *p);
    if (!p) return -1;
    c->times = p;
    c->cap = cap;
  }
  c->times[c->ntimes++] = t;
  return 0;
}

int sl_scan(sl_ctx *ctx, const uint8_t *buf, size_t len, sl_channels *tab,
            sl_scan_totals *tot) {
  memset(tab, 0, sizeof *tab);
  memset(tot, 0, sizeof *tot);
  sl_log log;
  sl_log_init(&log, buf, len);
  sl_record r;
  sl_issue is;
  int k;
  sl_shape *shape = malloc(sizeof *shape);
  if (!shape) return -1;
  while ((k = sl_log_next(&log, &r, &is)) != SL_END) {
    if (k == SL_ISSUE) {
      sl_warn_issue(ctx, &is);
      if (is.kind == SL_ISSUE_TRUNCATED) {
        tot->truncated = 1;
        tot->truncation = is;
      } else {
        if (tot->skipped_stretches++ == 0) tot->first_skip = is;
        tot->skipped_bytes += is.bytes;
      }
      continue;
    }
    if (tot->records++ == 0) tot->first_ts = tot->last_ts = r.timestamp;
    if (r.timestamp < tot->first_ts) tot->first_ts = r.timestamp;
    if (r.timestamp > tot->last_ts) tot->last_ts = r.timestamp;
    sl_channel *c = channel_for(ctx, tab, &r);
    if (!c) {
      if (tab->n < SL_MAX_CHANNELS) { /* realloc failed */
        free(shape);
        return -1;
      }
      tab->overflow++;
      continue;
    }
    c->count++;
    c->last_ts = r.timestamp;
    int64_t t = r.timestamp;
    if (c->type) {
      char why[128];
      if (sl_walk(c->type, r.data, r.data_len, shape, NULL, NULL, why, sizeof why) != 0) {
        if (c->bad++ == 0) snprintf(c->first_bad, sizeof c->first_bad, "%s", why);
        continue;
      }
      if (c->sim_clock) t = shape->ival[c->type->utime_field];
      if (!c->layout && !(c->layout = sl_layout_new(c->type))) {
        free(shape);
        return -1;
      }
      sl_layout_add(c->layout, shape);
    }
    if (push_time(c, t) != 0) {
      free(shape);
      return -1;
    }
  }
  free(shape);
  for (size_t i = 0; i < tab->n; i++)
    if (tab->ch[i].layout) sl_layout_finish(tab->ch[i].layout);
  return 0;
}

const sl_channel *sl_channel_pick(sl_ctx *ctx, const sl_channels *tab, const char *name) {
  int stub = 0;
  for (size_t i = 0; i < tab->n; i++) {
    const sl_channel *c = &tab->ch[i];
    if (strcmp(c->name, name) != 0) continue;
    if (!c->has_fingerprint) { /* messages shorter than a fingerprint: look on */
      stub = 1;
      continue;
    }
    if (!c->type) {
      snprintf(ctx->why, sizeof ctx->why,
               "%s: channel %s carries type 0x%016llx, not a type skog-log knows "
               "(skog-log types lists them)",
               ctx->log_name, name, (unsigned long long)c->fingerprint);
      return NULL;
    }
    if (!c->layout || !c->layout->fit) {
      snprintf(ctx->why, sizeof ctx->why, "%s: no message on %s decoded (the first: %s)",
               ctx->log_name, name, c->first_bad);
      return NULL;
    }
    return c;
  }
  if (stub) {
    snprintf(ctx->why, sizeof ctx->why, "%s: no message on %s decoded (shorter than a fingerprint)",
             ctx->log_name, name);
    return NULL;
  }
  /* Not there: name the channels that are. */
  char names[160] = "";
  size_t used = 0;
  for (size_t i = 0; i < tab->n && used + 1 < sizeof names; i++) {
    int dup = 0;
    for (size_t j = 0; j < i; j++) dup |= strcmp(tab->ch[j].name, tab->ch[i].name) == 0;
    if (dup) continue;
    int w = snprintf(names + used, sizeof names - used, "%s%s", used ? ", " : "", tab->ch[i].name);
    if (w < 0 || (size_t)w >= sizeof names - used) {
      snprintf(names + sizeof names - 4, 4, "...");
      break;
    }
    used += (size_t)w;
  }
  snprintf(ctx->why, sizeof ctx->why, "%s: no channel %s (channels: %s)", ctx->log_name, name,
           names[0] ? names : "none");
  return NULL;
}

uint64_t sl_channel_others(const sl_channels *tab, const sl_channel *c) {
  uint64_t n = 0;
  for (size_t i = 0; i < tab->n; i++)
    if (&tab->ch[i] != c && strcmp(tab->ch[i].name, c->name) == 0) n += tab->ch[i].count;
  return n;
}

void sl_channels_free(sl_channels *tab) {
  for (size_t i = 0; i < tab->n; i++) sl_layout_free(tab->ch[i].layout);
  for (size_t i = 0; i < tab->n; i++) free(tab->ch[i].times);
  free(tab->ch);
  memset(tab, 0, sizeof *tab);
}
