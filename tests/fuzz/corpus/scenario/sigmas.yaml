name: n4
points: [[0,0,0],[1,0,0],[0,1,0],[1,1,0.1]]
noise: {sigma_x: [1,1,1,1], sigma_y: [1,2,1,2]}
---
name: second
