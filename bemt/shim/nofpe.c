/* LD_PRELOAD shim for XFOIL: Debian's build enables gfortran floating-point
 * traps at start-up, and in batch mode (no graphics) the plotting code then
 * dies with SIGFPE after a converged point.  This no-op replaces the
 * runtime's trap switch (docs/physics.md §3.4). */
void _gfortran_set_fpe(int flags);

void _gfortran_set_fpe(int flags)
{
    (void)flags;
}
