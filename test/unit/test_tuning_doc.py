"""docs/tuning.md is what bench/tuning.py writes: every configuration it measures is on the page,
and each configuration changes exactly the value its label names."""
import os

from my_gurdy_description.bench import tuning
from my_gurdy_description.sim.params import sim_params

from repo_paths import ROOT


def test_each_variant_changes_only_its_value():
    base = sim_params()
    for label, changes in tuning.VARIANTS:
        params = tuning.variant_params(changes)
        differing = {(section, key) for section in base for key in base[section]
                     if params[section][key] != base[section][key]}
        assert differing == {(s, k) for s, values in changes.items() for k in values}, label
        for section, values in changes.items():
            for key, value in values.items():
                assert '%s.%s' % (section, key) in label and params[section][key] == value


def test_the_page_has_every_configuration_and_both_yaml_files_point_to_it():
    with open(os.path.join(ROOT, 'docs', 'tuning.md'), encoding='utf-8') as f:
        page = f.read()
    for label, _ in tuning.VARIANTS:
        assert '| %s |' % label in page, label
    assert '## Walking (config/gait/walk.yaml)' in page
    for name in ('config/sim.yaml', 'config/gait/walk.yaml'):
        with open(os.path.join(ROOT, name), encoding='utf-8') as f:
            assert 'docs/tuning.md (python3 -m my_gurdy_description.bench.tuning)' in f.read()
