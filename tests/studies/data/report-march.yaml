# A short march for the tests of what a march writes: 4 minutes with 10 kg on the sagittal model
# (10 intervals), drinking every 2 minutes.
name: report-march
person: {sex: male, percentile: 50}
gait: {model: sagittal, intervals: 10}
load: {mass: 10}
route: [{duration_min: 4}]
drinking: {every_min: 2, volume_L: 0.1}
