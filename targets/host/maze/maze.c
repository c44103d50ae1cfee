#include "maze.h"

#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* The text as a grid of lines (without their line ends). */
typedef struct {
  const char *text;
  size_t *starts;
  int *lengths;
  int rows, cols;
} grid;

static char at(const grid *g, int r, int c) {
  if (r < 0 || r >= g->rows || c < 0 || c >= g->lengths[r]) return ' ';
  return g->text[g->starts[r] + (size_t)c];
}

static bool is_node(char c) { return c == 'S' || c == 'G' || c == '+'; }

static bool fail(maze_error *e, const grid *g, int r, int c, const char *format, ...) {
  e->line = r + 1;
  e->column = c + 1;
  e->offset = r < g->rows ? g->starts[r] + (size_t)c : 0;
  va_list args;
  va_start(args, format);
  vsnprintf(e->message, sizeof e->message, format, args);
  va_end(args);
  return false;
}

static bool split_lines(const char *text, size_t length, grid *g) {
  int rows = 1;
  for (size_t i = 0; i < length; ++i) rows += text[i] == '\n';
  g->text = text;
  g->starts = malloc(sizeof *g->starts * (size_t)rows);
  g->lengths = malloc(sizeof *g->lengths * (size_t)rows);
  if (!g->starts || !g->lengths) return false;
  g->rows = 0;
  g->cols = 0;
  size_t begin = 0;
  for (size_t i = 0; i <= length; ++i) {
    if (i < length && text[i] != '\n') continue;
    size_t end = i;
    if (end > begin && text[end - 1] == '\r') --end;
    g->starts[g->rows] = begin;
    g->lengths[g->rows] = (int)(end - begin);
    if (g->lengths[g->rows] > g->cols) g->cols = g->lengths[g->rows];
    ++g->rows;
    begin = i + 1;
  }
  /* A final line end does not start another line. */
  if (g->rows > 1 && g->lengths[g->rows - 1] == 0 && length > 0 && text[length - 1] == '\n') --g->rows;
  return true;
}

static const char *character_name(char c, char *buffer, size_t size) {
  if (c == '\t') return "a tab";
  if ((unsigned char)c < 0x20 || (unsigned char)c >= 0x7f) {
    snprintf(buffer, size, "byte 0x%02x", (unsigned char)c);
  } else {
    snprintf(buffer, size, "'%c'", c);
  }
  return buffer;
}

/* Joins node `a` (heading `h` out of it) and node `b` by a segment. */
static void join(maze *m, int a, int b, int h, int length) {
  m->nodes[a].next[h] = b;
  m->nodes[a].length[h] = length;
  m->nodes[b].next[maze_behind(h)] = a;
  m->nodes[b].length[maze_behind(h)] = length;
}

static int degree(const maze_node *n) {
  int d = 0;
  for (int h = 0; h < 4; ++h) d += n->next[h] >= 0;
  return d;
}

static bool find_nodes(const grid *g, maze *m, int *index, maze_error *e) {
  int first_s = -1, first_g = -1;
  char name[16];
  for (int r = 0; r < g->rows; ++r) {
    for (int c = 0; c < g->lengths[r]; ++c) {
      char ch = at(g, r, c);
      if (!is_node(ch)) {
        if (ch != ' ' && ch != '-' && ch != '|') {
          return fail(e, g, r, c, "%s is not a maze character (expected 'S', 'G', '+', '-', '|' or a space)",
                      character_name(ch, name, sizeof name));
        }
        continue;
      }
      int k = m->count++;
      maze_node *n = &m->nodes[k];
      *n = (maze_node){r, c, ch, {-1, -1, -1, -1}, {0, 0, 0, 0}};
      index[r * g->cols + c] = k;
      int *first = ch == 'S' ? &first_s : ch == 'G' ? &first_g : NULL;
      if (first && *first >= 0) {
        const maze_node *other = &m->nodes[*first];
        return fail(e, g, r, c, "a second %s '%c'; the first is at line %d, column %d", ch == 'S' ? "start" : "goal", ch,
                    other->row + 1, other->col + 1);
      }
      if (first) *first = k;
    }
  }
  if (first_s < 0) return fail(e, g, 0, 0, "the maze has no start 'S'");
  if (first_g < 0) return fail(e, g, 0, 0, "the maze has no goal 'G'");
  m->start = first_s;
  m->goal = first_g;
  return true;
}

/* Runs of '-' along rows (vertical = false) or of '|' down columns. */
static bool find_segments(const grid *g, maze *m, const int *index, bool vertical, maze_error *e) {
  char line = vertical ? '|' : '-';
  int outer = vertical ? g->cols : g->rows;
  int inner = vertical ? g->rows : g->cols;
  for (int o = 0; o < outer; ++o) {
    for (int i = 0; i < inner; ++i) {
#define CELL(k) (vertical ? at(g, (k), o) : at(g, o, (k)))
#define ROW(k) (vertical ? (k) : o)
#define COL(k) (vertical ? o : (k))
      if (CELL(i) != line || CELL(i - 1) == line) continue;
      int end = i;
      while (CELL(end + 1) == line) ++end;
      if (!is_node(CELL(i - 1))) {
        return fail(e, g, ROW(i), COL(i), "this '%c' segment has no node ('S', 'G' or '+') %s", line,
                    vertical ? "above it" : "at its left end");
      }
      if (!is_node(CELL(end + 1))) {
        return fail(e, g, ROW(end), COL(end), "this '%c' segment has no node ('S', 'G' or '+') %s", line,
                    vertical ? "below it" : "at its right end");
      }
      int a = index[ROW(i - 1) * g->cols + COL(i - 1)];
      int b = index[ROW(end + 1) * g->cols + COL(end + 1)];
      join(m, a, b, vertical ? MAZE_SOUTH : MAZE_EAST, end - i + 2);
      i = end;
#undef CELL
#undef ROW
#undef COL
    }
  }
  return true;
}

static bool check_nodes(const grid *g, maze *m, maze_error *e) {
  for (int k = 0; k < m->count; ++k) {
    const maze_node *n = &m->nodes[k];
    int d = degree(n);
    if (d == 0) return fail(e, g, n->row, n->col, "this node is on no segment");
    if (k == m->start && d != 1) {
      return fail(e, g, n->row, n->col, "the start 'S' must have exactly one segment; it has %d", d);
    }
  }
  for (int h = 0; h < 4; ++h) {
    if (m->nodes[m->start].next[h] >= 0) m->start_heading = h;
  }
  return true;
}

bool maze_parse(const char *text, size_t length, maze *out, maze_error *error) {
  memset(out, 0, sizeof *out);
  grid g = {0};
  int *index = NULL;
  bool ok = split_lines(text, length, &g);
  if (ok) {
    size_t cells = (size_t)g.rows * (size_t)(g.cols > 0 ? g.cols : 1);
    index = calloc(cells, sizeof *index);
    out->nodes = malloc(sizeof *out->nodes * cells);
    ok = index && out->nodes;
  }
  if (!ok) {
    snprintf(error->message, sizeof error->message, "out of memory");
    error->line = error->column = 1;
    error->offset = 0;
  } else {
    out->rows = g.rows;
    out->cols = g.cols;
    ok = find_nodes(&g, out, index, error) && find_segments(&g, out, index, false, error) &&
         find_segments(&g, out, index, true, error) && check_nodes(&g, out, error);
  }
  free(index);
  free(g.starts);
  free(g.lengths);
  if (!ok) maze_free(out);
  return ok;
}

void maze_free(maze *m) {
  free(m->nodes);
  m->nodes = NULL;
  m->count = 0;
}

bool maze_is_intersection(const maze *m, int node) {
  const maze_node *n = &m->nodes[node];
  if (n->kind != '+' || degree(n) != 2) return true;
  return !((n->next[MAZE_NORTH] >= 0 && n->next[MAZE_SOUTH] >= 0) || (n->next[MAZE_EAST] >= 0 && n->next[MAZE_WEST] >= 0));
}
