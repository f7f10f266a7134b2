# Kite-dynamics plugins; kite_physics/ holds the building blocks they share
# (wind profiles, wing aerodynamics, tether drag lumping).
add_subdirectory(dual_kite)
add_subdirectory(single_kite)
