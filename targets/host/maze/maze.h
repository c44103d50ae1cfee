/* A line maze read from its text form (docs/maze.md): nodes 'S', 'G' and
 * '+', joined by runs of '-' (on a row) and '|' (in a column). The same
 * parser checks a maze file in aslc and loads it in the simulation. */
#ifndef ASLC_MAZE_H
#define ASLC_MAZE_H

#include <stdbool.h>
#include <stddef.h>

enum maze_heading { MAZE_NORTH, MAZE_EAST, MAZE_SOUTH, MAZE_WEST };

typedef struct {
  int row, col;         /* 0-based line and character of the node in the file */
  char kind;            /* 'S', 'G' or '+' */
  int next[4];          /* the node a segment leads to, per heading; -1: none */
  int length[4];        /* that segment's length in units of 10 cm */
} maze_node;

typedef struct {
  maze_node *nodes;
  int count;
  int start, goal;      /* node indices */
  int start_heading;    /* along the start's only segment */
  int rows, cols;       /* extent of the text */
} maze;

typedef struct {
  int line, column;     /* 1-based, as editors count */
  size_t offset;        /* byte offset in the text */
  char message[160];
} maze_error;

/* Parses `length` bytes of text. On success fills `out` (free it with
 * maze_free) and returns true; otherwise fills `error` with the first
 * problem and its position. */
bool maze_parse(const char *text, size_t length, maze *out, maze_error *error);
void maze_free(maze *m);

/* Where the robot stops: a line end, a corner, a junction, S or G. A '+'
 * with two segments in a straight line is a point the line runs through. */
bool maze_is_intersection(const maze *m, int node);

static inline int maze_left_of(int heading) { return (heading + 3) % 4; }
static inline int maze_right_of(int heading) { return (heading + 1) % 4; }
static inline int maze_behind(int heading) { return (heading + 2) % 4; }

#endif
