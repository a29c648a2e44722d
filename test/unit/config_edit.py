"""Test helper: a deep copy of a YAML-like mapping with one value replaced at a key path."""
import copy


def with_value(data, path, value):
    data = copy.deepcopy(data)
    node = data
    for key in path[:-1]:
        node = node[key]
    node[path[-1]] = value
    return data
