/* hfdea check's summary.json lookup: a validating skipper over JSON text,
 * enough to walk to a member by a dotted path ("settling.unsettled_dwells",
 * "events[0].time_s") and read one number.  summary.json is small, so every
 * lookup rescans the text.  Apart from check.c because it is a parser of its
 * own, tested on its own (tests/check/test_lookup.c). */
#include <stdlib.h>
#include <string.h>

#include "check/check.h"
#include "check/check_impl.h"
#include "hfdea/status.h"

enum {
  JSON_MAX_NESTING = 64, /* deeper JSON is rejected as malformed */
  JSON_KEY_LEN = 256     /* longer keys are compared truncated   */
};

static const char *json_ws(const char *p) {
  while (*p == ' ' || *p == '\t' || *p == '\n' || *p == '\r') p++;
  return p;
}

/* p at '"': decode the string into key (truncated to size, may be NULL) and
 * return the character after the closing quote, or NULL if malformed. */
static const char *json_string(const char *p, char *key, size_t size) {
  size_t n = 0;
  if (*p != '"') return NULL;
  for (p++; *p && *p != '"'; p++) {
    char c = *p;
    if (c == '\\') {
      p++;
      switch (*p) {
        case 'n': c = '\n'; break;
        case 't': c = '\t'; break;
        case 'r': c = '\r'; break;
        case 'b': c = '\b'; break;
        case 'f': c = '\f'; break;
        case 'u': /* \uXXXX: kept as '?', keys of summary.json are ASCII */
          for (int k = 0; k < 4; k++)
            if (!p[1 + k]) return NULL;
          p += 4;
          c = '?';
          break;
        case '\0': return NULL;
        default: c = *p; break; /* \" \\ \/ */
      }
    }
    if (key && n + 1 < size) key[n++] = c;
  }
  if (key && size) key[n] = '\0';
  return *p == '"' ? p + 1 : NULL;
}

static const char *json_literal(const char *p, const char *word) {
  size_t n = strlen(word);
  return strncmp(p, word, n) == 0 ? p + n : NULL;
}

/* p at a value: return the character after it, or NULL if malformed. */
static const char *json_skip(const char *p, int depth) {
  if (depth > JSON_MAX_NESTING) return NULL;
  p = json_ws(p);
  if (*p == '{' || *p == '[') {
    const char close = *p == '{' ? '}' : ']';
    const int object = *p == '{';
    p = json_ws(p + 1);
    if (*p == close) return p + 1;
    for (;;) {
      if (object) {
        p = json_string(json_ws(p), NULL, 0);
        if (!p) return NULL;
        p = json_ws(p);
        if (*p != ':') return NULL;
        p++;
      }
      p = json_skip(p, depth + 1);
      if (!p) return NULL;
      p = json_ws(p);
      if (*p == close) return p + 1;
      if (*p != ',') return NULL;
      p++;
    }
  }
  if (*p == '"') return json_string(p, NULL, 0);
  if (*p == 't') return json_literal(p, "true");
  if (*p == 'f') return json_literal(p, "false");
  if (*p == 'n') return json_literal(p, "null");
  char *end = NULL;
  strtod(p, &end);
  return end && end != p ? end : NULL;
}

/* p at '{': find member `name`; on success *value points at its value.  When
 * absent, the member names are listed into why.  Returns 1 found, 0 absent,
 * -1 malformed. */
static int json_member(const char *p, const char *name, const char **value, char *names,
                       size_t names_size) {
  char key[JSON_KEY_LEN];
  names[0] = '\0';
  p = json_ws(p + 1);
  if (*p == '}') return 0;
  for (int count = 0;; count++) {
    p = json_string(json_ws(p), key, sizeof key);
    if (!p) return -1;
    p = json_ws(p);
    if (*p != ':') return -1;
    p = json_ws(p + 1);
    if (!strcmp(key, name)) {
      *value = p;
      return 1;
    }
    hfdea_check_append(names, names_size, "%s%s", count ? ", " : "", key);
    p = json_skip(p, 1);
    if (!p) return -1;
    p = json_ws(p);
    if (*p == '}') return 0;
    if (*p != ',') return -1;
    p++;
  }
}

/* p at '[': find element `index`; on success *value points at it.  *count
 * receives the number of elements when the index is out of range.  Returns 1
 * found, 0 out of range, -1 malformed. */
static int json_element(const char *p, long index, const char **value, long *count) {
  p = json_ws(p + 1);
  *count = 0;
  if (*p == ']') return 0;
  for (long i = 0;; i++) {
    p = json_ws(p);
    if (i == index) {
      *value = p;
      return 1;
    }
    p = json_skip(p, 1);
    if (!p) return -1;
    *count = i + 1;
    p = json_ws(p);
    if (*p == ']') return 0;
    if (*p != ',') return -1;
    p++;
  }
}

static const char *json_kind(const char *p) {
  switch (*p) {
    case '{': return "an object";
    case '[': return "a list";
    case '"': return "a string";
    case 'n': return "null";
    default: return "a value";
  }
}

/* "the top level" or "'reference'", for messages about the node at `done`. */
static void node_name(char *buf, size_t size, const char *path, size_t done) {
  if (done == 0)
    snprintf(buf, size, "the top level");
  else
    snprintf(buf, size, "'%.*s'", (int)(done - 1), path);
}

int hfdea_check_json_number(const char *json, const char *path, double *value, char *why,
                            size_t why_size) {
  const char *p = json_ws(json);
  const char *seg = path;
  char where[HFDEA_KEY_LEN + 8], names[HFDEA_CHECK_WHY_LEN];
  why[0] = '\0';
  while (*seg) {
    const char *dot = strchr(seg, '.');
    size_t len = dot ? (size_t)(dot - seg) : strlen(seg);
    char name[HFDEA_KEY_LEN];
    if (len == 0 || len >= sizeof name) {
      snprintf(why, why_size, "empty or too long part in key path '%s'", path);
      return HFDEA_ERR_INPUT;
    }
    memcpy(name, seg, len);
    name[len] = '\0';
    node_name(where, sizeof where, path, (size_t)(seg - path));
    const char *next = NULL;
    if (*p == '{') {
      int rc = json_member(p, name, &next, names, sizeof names);
      if (rc < 0) {
        snprintf(why, why_size, "malformed JSON");
        return HFDEA_ERR_INPUT;
      }
      if (rc == 0) {
        if (names[0])
          snprintf(why, why_size, "unknown key '%s' at %s (expected one of: %s)", name, where,
                   names);
        else
          snprintf(why, why_size, "unknown key '%s' at %s (an empty object)", name, where);
        return HFDEA_ERR_INPUT;
      }
    } else if (*p == '[') {
      char *end = NULL;
      long index = strtol(name, &end, 10);
      long count = 0;
      if (*end || name[0] < '0' || name[0] > '9') {
        snprintf(why, why_size, "%s is a list: expected an index 0, 1, ... (found '%s')", where,
                 name);
        return HFDEA_ERR_INPUT;
      }
      int rc = json_element(p, index, &next, &count);
      if (rc < 0) {
        snprintf(why, why_size, "malformed JSON");
        return HFDEA_ERR_INPUT;
      }
      if (rc == 0) {
        snprintf(why, why_size, "index %ld is out of range at %s (the list has %ld element%s)",
                 index, where, count, count == 1 ? "" : "s");
        return HFDEA_ERR_INPUT;
      }
    } else {
      snprintf(why, why_size, "%s is %s, not an object: it has no key '%s'", where,
               json_kind(p), name);
      return HFDEA_ERR_INPUT;
    }
    p = json_ws(next);
    seg = dot ? dot + 1 : seg + len;
  }
  node_name(where, sizeof where, path, strlen(path) + 1);
  if (json_literal(p, "true") || json_literal(p, "false")) {
    *value = *p == 't' ? 1.0 : 0.0;
    return HFDEA_OK;
  }
  if (*p == '{') {
    const char *unused = NULL;
    json_member(p, "", &unused, names, sizeof names);
    snprintf(why, why_size, "%s is an object, not a number (its keys: %s)", where, names);
    return HFDEA_ERR_INPUT;
  }
  if (*p == '[' || *p == '"' || *p == 'n') {
    snprintf(why, why_size, "%s is %s, not a number", where, json_kind(p));
    return HFDEA_ERR_INPUT;
  }
  char *end = NULL;
  double v = strtod(p, &end);
  if (end == p) {
    snprintf(why, why_size, "malformed JSON at %s", where);
    return HFDEA_ERR_INPUT;
  }
  *value = v;
  return HFDEA_OK;
}

