# expect: <top level>: expected a mapping of sections, got list
- name: bad
- arena: {}
