name: a
points: &p [[0.1,0,0],[-0.05,0.08,0],[-0.07,-0.06,0]]
eval: {z_min: 1e-9, rank_rtol: 1e-10}
x: *p
