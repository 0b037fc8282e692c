/*
** sweep.h: `tentacle sweep` (sweep.c with its Lua part sweep.lua), called
** by the host's main (tentacle.c).
*/
#ifndef SWEEP_H
#define SWEEP_H

/* tentacle sweep ARGS...: the exit status */
int host_sweep(int argc, char **argv);

#endif
