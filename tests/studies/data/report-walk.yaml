name: sagittal-walk
speed: 1.34
model: sagittal
mesh: {intervals: 15, half_stride: true}
solver: {threads: 1}
