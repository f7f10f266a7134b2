# METIS asked of a MUMPS built without it (Debian's): refused with the
# reason, since MUMPS would order with QAMD instead and say nothing.
solver:
  type: ipopt
  mumps_pivot_order: metis
