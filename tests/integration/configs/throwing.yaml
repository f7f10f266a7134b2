convection: {type: throwing}
