study: posture
scenario: cab
axes:
  - {name: avatar, avatars: boundary}
  - {name: measure, path: measure, values: [discomfort, effort]}
