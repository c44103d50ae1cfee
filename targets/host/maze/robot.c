#include "robot.h"

#include <stdlib.h>
#include <string.h>

const char *const robot_action_names[ROBOT_ACTIONS] = {"follow_segment", "check_situation", "turn_left", "turn_right",
                                                       "forward",        "rotate_180",      "stop"};

static bool remember(robot *r, int node) {
  if (r->path_length == r->path_capacity) {
    unsigned capacity = r->path_capacity ? 2 * r->path_capacity : 64;
    int *bigger = realloc(r->path, sizeof *bigger * capacity);
    if (!bigger) return false;
    r->path = bigger;
    r->path_capacity = capacity;
  }
  r->path[r->path_length++] = node;
  return true;
}

bool robot_start(robot *r, const maze *m) {
  memset(r, 0, sizeof *r);
  r->maze = m;
  r->node = m->start;
  r->heading = m->start_heading;
  return remember(r, r->node);
}

void robot_free(robot *r) {
  free(r->path);
  r->path = NULL;
}

static bool line_towards(const robot *r, int heading) { return r->maze->nodes[r->node].next[heading] >= 0; }

/* Along the line ahead, through straight points, to the next intersection. */
static bool follow_segment(robot *r) {
  if (!line_towards(r, r->heading)) return false;
  int units = 0;
  do {
    const maze_node *here = &r->maze->nodes[r->node];
    units += here->length[r->heading];
    r->node = here->next[r->heading];
  } while (!maze_is_intersection(r->maze, r->node));
  r->distance_m += units * ROBOT_UNIT_M;
  r->time_s += units * ROBOT_UNIT_M / ROBOT_SPEED_M_PER_S;
  r->at_intersection = true;
  /* What it sensed belongs to the intersection it left. */
  r->path_left = r->path_straight = r->path_right = r->goal_found = false;
  if (r->node == r->maze->goal) r->reached_goal = true;
  return remember(r, r->node);
}

static void check_situation(robot *r) {
  r->path_left = line_towards(r, maze_left_of(r->heading));
  r->path_straight = line_towards(r, r->heading);
  r->path_right = line_towards(r, maze_right_of(r->heading));
  r->goal_found = r->node == r->maze->goal;
  r->at_intersection = false; /* it drove onto the intersection to sense */
  r->time_s += ROBOT_SENSE_S;
}

static bool turn(robot *r, int heading, double seconds) {
  if (!line_towards(r, heading)) return false;
  r->heading = heading;
  r->time_s += seconds;
  return true;
}

bool robot_act(robot *r, enum robot_action action) {
  bool ok = !r->stopped;
  if (ok) {
    switch (action) {
      case ROBOT_FOLLOW_SEGMENT: ok = follow_segment(r); break;
      case ROBOT_CHECK_SITUATION: check_situation(r); break;
      case ROBOT_TURN_LEFT: ok = turn(r, maze_left_of(r->heading), ROBOT_TURN_S); break;
      case ROBOT_TURN_RIGHT: ok = turn(r, maze_right_of(r->heading), ROBOT_TURN_S); break;
      case ROBOT_FORWARD: ok = turn(r, r->heading, 0.0); break;
      case ROBOT_ROTATE_180: ok = turn(r, maze_behind(r->heading), ROBOT_U_TURN_S); break;
      case ROBOT_STOP: r->stopped = true; break;
      default: ok = false; break;
    }
  }
  if (action < ROBOT_ACTIONS) ++(ok ? r->done : r->refused)[action];
  return ok;
}
