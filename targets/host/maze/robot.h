/* The simulated robot in a line maze: where it is, what it last sensed,
 * and the simulated time its actions took (docs/maze.md has the model). */
#ifndef ASLC_MAZE_ROBOT_H
#define ASLC_MAZE_ROBOT_H

#include "maze.h"

/* The time model, from Pololu's 3pi maze solver (timed turns of 200 ms,
 * 400 ms for the U-turn, 250 ms driving onto an intersection while
 * sensing) and a line-following speed of 0.25 m/s. */
#define ROBOT_SPEED_M_PER_S 0.25
#define ROBOT_SENSE_S 0.25
#define ROBOT_TURN_S 0.2
#define ROBOT_U_TURN_S 0.4
#define ROBOT_UNIT_M 0.1 /* one unit of segment length */

enum robot_action {
  ROBOT_FOLLOW_SEGMENT,
  ROBOT_CHECK_SITUATION,
  ROBOT_TURN_LEFT,
  ROBOT_TURN_RIGHT,
  ROBOT_FORWARD,
  ROBOT_ROTATE_180,
  ROBOT_STOP,
  ROBOT_ACTIONS
};

extern const char *const robot_action_names[ROBOT_ACTIONS];

typedef struct {
  const maze *maze;
  int node, heading;
  bool at_intersection, path_left, path_straight, path_right, goal_found;
  bool stopped, reached_goal;
  double time_s, distance_m;
  unsigned done[ROBOT_ACTIONS];    /* successful actions, per action */
  unsigned refused[ROBOT_ACTIONS]; /* failed ones */
  int *path;                       /* nodes where it stopped, S first */
  unsigned path_length, path_capacity;
} robot;

/* At S, facing along its segment. */
bool robot_start(robot *r, const maze *m);
void robot_free(robot *r);

/* Performs an action; false if it fails (nothing changes then). */
bool robot_act(robot *r, enum robot_action action);

#endif
