name: bad
convention: standard
notes: an unclosed flow sequence
joints: [ {type: revolute, a: 1
