# An include naming the including file's own folder: reading a folder threw the stream's exception
# past the avatar file's refusal.
include: ""
