# Open-loop replay of this optimum over 5 loops of 9.91896 s: the dynamics integrated in time
# with the optimal controls (controls.csv, held per interval) from the optimal state at t = 0, with the wake it sheds from a vortex-free start.
# Written by kitewake optimize; run: kitewake simulate replay.yaml --out replay
dynamics:
  type: dual_kite
  fictitious_forces: true
wake:
  type: hybrid
  core_radius: 4.5
  near_wake_time: 4.9594784673564067
  own_loop_time: 4.9594784673564067
  other_loop_time: 9.9189569347128135
convection:
  type: far
simulate:
  mode: time_marching
  duration: 49.594784673564064
  output_interval: 0.099189569347128137
  controls: controls.csv
  controls_interpolation: hold
  controls_period: 9.9189569347128135
  rtol: 1e-08
  atol: 1e-08
  initial_state:
    q0.x: 666.38354576959102
    q0.y: -14.41248973385307
    q0.z: 213.83466906793473
    dq0.x: 1.5028350688606269
    dq0.y: 0
    dq0.z: -4.6834589776105435
    q1.x: 1039.7997732878625
    q1.y: 121.3070277484937
    q1.z: 477.26484665884561
    dq1.x: -4.535496196926001
    dq1.y: -111.45521433822192
    dq1.z: 61.305205091195553
    CL1: 1
    psi1: -0.12477164314829575
    q2.x: 1118.4494929051655
    q2.y: -165.45801311803257
    q2.z: 222.6068588499318
    dq2.x: 40.119191555514327
    dq2.y: 112.89328318064645
    dq2.z: -51.161789028641799
    CL2: 1
    psi2: -0.17811045826759023
    l_t: 700
    l_s: 476.71287122838066
    d_t: 0.064230894387370022
    d_s: 0.034915358105777089
  wake_step: 0.049594784673564069
  near_wake_cutoff: 4.9594784673564067
