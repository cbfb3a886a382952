# A short march for the tests of what a march writes: 20 minutes with 10 kg on the sagittal model
# (10 intervals), drinking every 10 minutes.
name: report-march
person: {sex: male, percentile: 50}
gait: {model: sagittal, intervals: 10}
load: {mass: 10}
route: [{duration_min: 20}]
drinking: {every_min: 10, volume_L: 0.2}
