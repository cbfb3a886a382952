# The base scenario's name empty (a YAML tag alone): it named the sweep file's own folder, and
# reading a folder threw the stream's exception past the sweep's refusal.
name: folder
study: posture
scenario: !cab
axes:
  - {name: avatar, avatars: [{sex: male, percentile: 50}]}
