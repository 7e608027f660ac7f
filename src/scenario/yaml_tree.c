/* YAML text -> a small node tree, built from libyaml events.
 *
 * Why events and not yaml_parser_load(): we bound the nesting depth and the node
 * count ourselves (deeply nested junk must not exhaust memory or the stack),
 * refuse aliases (no "billion laughs"), and keep each node's line and column. */
#include <stdlib.h>
#include <string.h>
#include <yaml.h>

#include "hfdea/status.h"
#include "scenario/scenario_impl.h"

/* Messages are built in bounded buffers and truncated on purpose when a user
 * writes absurdly long keys or values. */
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wformat-truncation"
#endif

typedef struct builder {
  const char *where;
  int with_lines;
  hfdea_diagnostics *diag;
  const char *text;
  size_t length;
  ynode *root;
  ynode *stack[HFDEA_MAX_DEPTH + 1];
  int depth;
  int n_nodes;
} builder;

void hfdea_yn_free(ynode **n) {
  if (!n || !*n) return;
  for (int i = 0; i < (*n)->n_kids; i++) hfdea_yn_free(&(*n)->kid[i]);
  free((*n)->kid);
  free((*n)->text);
  free(*n);
  *n = NULL;
}

/* Report at a 0-based mark. */
static void report(builder *b, int line0, int col0, const char *fmt, const char *a,
                   const char *c) {
  char what[512];
  snprintf(what, sizeof what, fmt, a ? a : "", c ? c : "");
  if (b->with_lines)
    hfdea_diag_addf(b->diag, "%s:%d:%d: yaml: %s", b->where, line0 + 1, col0 + 1, what);
  else
    hfdea_diag_addf(b->diag, "%s: yaml: %s", b->where, what);
}

/* 0-based line and column of byte `offset` of the text. */
static void offset_to_mark(const builder *b, size_t offset, int *line, int *col) {
  int l = 0, c = 0;
  for (size_t i = 0; i < offset && i < b->length; i++) {
    if (b->text[i] == '\n') {
      l++;
      c = 0;
    } else if (((unsigned char)b->text[i] & 0xC0) != 0x80) {
      c++;
    }
  }
  *line = l;
  *col = c;
}

static int add_child(ynode *parent, ynode *child) {
  if (parent->n_kids == parent->cap_kids) {
    int cap = parent->cap_kids ? 2 * parent->cap_kids : 8;
    ynode **k = realloc(parent->kid, (size_t)cap * sizeof *k);
    if (!k) return HFDEA_ERR_MEMORY;
    parent->kid = k;
    parent->cap_kids = cap;
  }
  parent->kid[parent->n_kids++] = child;
  return HFDEA_OK;
}

/* Attach a new node to the open collection (or make it the root). */
static int attach(builder *b, ynode *n) {
  if (++b->n_nodes > HFDEA_MAX_NODES) {
    hfdea_yn_free(&n);
    return HFDEA_ERR_INPUT;
  }
  if (b->depth == 0) {
    if (b->root) {
      hfdea_yn_free(&n);
      return HFDEA_ERR_INTERNAL;
    }
    b->root = n;
    return HFDEA_OK;
  }
  int rc = add_child(b->stack[b->depth - 1], n);
  if (rc) hfdea_yn_free(&n);
  return rc;
}

static ynode *new_node(yn_type t, const yaml_mark_t *m) {
  ynode *n = calloc(1, sizeof *n);
  if (!n) return NULL;
  n->type = t;
  n->line = (int)m->line + 1;
  n->column = (int)m->column + 1;
  return n;
}

static int handle_event(builder *b, const yaml_event_t *ev, int *done) {
  const yaml_mark_t *m = &ev->start_mark;
  switch (ev->type) {
    case YAML_STREAM_START_EVENT:
    case YAML_DOCUMENT_END_EVENT:
      return HFDEA_OK;
    case YAML_DOCUMENT_START_EVENT:
      if (b->root) {
        report(b, (int)m->line, (int)m->column,
               "a second YAML document (found '---' after the first; expected one scenario "
               "per file)%s%s", NULL, NULL);
        return HFDEA_ERR_INPUT;
      }
      return HFDEA_OK;
    case YAML_STREAM_END_EVENT:
      *done = 1;
      return HFDEA_OK;
    case YAML_ALIAS_EVENT:
      report(b, (int)m->line, (int)m->column,
             "aliases are not supported (found '*%s'; expected the value written out)%s",
             (const char *)ev->data.alias.anchor, NULL);
      return HFDEA_ERR_INPUT;
    case YAML_SCALAR_EVENT: {
      ynode *n = new_node(YN_SCALAR, m);
      if (!n) return HFDEA_ERR_MEMORY;
      n->text = malloc(ev->data.scalar.length + 1);
      if (!n->text) {
        free(n);
        return HFDEA_ERR_MEMORY;
      }
      memcpy(n->text, ev->data.scalar.value, ev->data.scalar.length);
      n->text[ev->data.scalar.length] = '\0';
      if (strlen(n->text) != ev->data.scalar.length) {
        /* an escaped NUL ("\0") inside a quoted scalar */
        report(b, (int)m->line, (int)m->column,
               "a NUL character inside a string (found '\\0'; expected text)%s%s", NULL, NULL);
        hfdea_yn_free(&n);
        return HFDEA_ERR_INPUT;
      }
      n->quoted = ev->data.scalar.style == YAML_SINGLE_QUOTED_SCALAR_STYLE ||
                  ev->data.scalar.style == YAML_DOUBLE_QUOTED_SCALAR_STYLE;
      int rc = attach(b, n);
      if (rc == HFDEA_ERR_INPUT)
        report(b, (int)m->line, (int)m->column,
               "too many YAML nodes (expected a scenario, not a data dump)%s%s", NULL, NULL);
      return rc;
    }
    case YAML_SEQUENCE_START_EVENT:
    case YAML_MAPPING_START_EVENT: {
      if (b->depth >= HFDEA_MAX_DEPTH) {
        report(b, (int)m->line, (int)m->column,
               "nesting too deep (found more than 32 levels; expected a scenario a few "
               "levels deep)%s%s", NULL, NULL);
        return HFDEA_ERR_INPUT;
      }
      ynode *n = new_node(ev->type == YAML_MAPPING_START_EVENT ? YN_MAP : YN_SEQ, m);
      if (!n) return HFDEA_ERR_MEMORY;
      int rc = attach(b, n);
      if (rc == HFDEA_ERR_INPUT)
        report(b, (int)m->line, (int)m->column,
               "too many YAML nodes (expected a scenario, not a data dump)%s%s", NULL, NULL);
      if (rc) return rc;
      b->stack[b->depth++] = n;
      return HFDEA_OK;
    }
    case YAML_SEQUENCE_END_EVENT:
    case YAML_MAPPING_END_EVENT:
      if (b->depth > 0) b->depth--;
      return HFDEA_OK;
    default:
      return HFDEA_OK;
  }
}

int hfdea_yn_parse(const char *text, size_t length, const char *where, int with_lines,
                   ynode **root, hfdea_diagnostics *diag) {
  *root = NULL;
  builder b;
  memset(&b, 0, sizeof b);
  b.where = where;
  b.with_lines = with_lines;
  b.diag = diag;
  b.text = text;
  b.length = length;
  yaml_parser_t parser;
  if (!yaml_parser_initialize(&parser)) return HFDEA_ERR_MEMORY;
  yaml_parser_set_input_string(&parser, (const unsigned char *)text, length);
  yaml_parser_set_encoding(&parser, YAML_UTF8_ENCODING);
  int rc = HFDEA_OK, done = 0;
  while (!done && rc == HFDEA_OK) {
    yaml_event_t ev;
    if (!yaml_parser_parse(&parser, &ev)) {
      int line = (int)parser.problem_mark.line, col = (int)parser.problem_mark.column;
      if (parser.error == YAML_READER_ERROR) offset_to_mark(&b, parser.problem_offset, &line, &col);
      if (parser.error == YAML_MEMORY_ERROR) {
        rc = HFDEA_ERR_MEMORY;
        break;
      }
      const char *problem = parser.problem ? parser.problem : "syntax error";
      if (parser.error == YAML_READER_ERROR)
        report(&b, line, col,
               "not valid UTF-8 text (%s; expected a UTF-8 YAML text file)%s", problem, NULL);
      else if (parser.context)
        report(&b, line, col, "%s (%s)", problem, parser.context);
      else
        report(&b, line, col, "%s%s", problem, NULL);
      rc = HFDEA_ERR_INPUT;
      break;
    }
    rc = handle_event(&b, &ev, &done);
    yaml_event_delete(&ev);
  }
  yaml_parser_delete(&parser);
  if (rc) {
    hfdea_yn_free(&b.root);
    return rc;
  }
  *root = b.root;
  return HFDEA_OK;
}
