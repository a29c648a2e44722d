"""A benchmark's report written as a Markdown page: the command, the machine and the printed lines."""
from my_gurdy_description.bench import markdown


def test_the_page_holds_the_command_and_what_was_printed(tmp_path, capsys):
    path = tmp_path / 'bench.md'
    with markdown.written(str(path), 'Speed', 'python3 -m x --quick'):
        print('summary: raw 30x')
    assert capsys.readouterr().out == 'summary: raw 30x\n'          # printed as usual
    text = path.read_text()
    assert text.startswith('# Speed\n\nRegenerate with `python3 -m x --quick`.')
    assert '```\nsummary: raw 30x\n```\n' in text and 'cores' in text


def test_no_path_writes_nothing_and_an_unwritable_one_is_one_line(tmp_path, capsys):
    with markdown.written(None, 'Speed', 'cmd'):
        print('a')
    with markdown.written(str(tmp_path / 'no' / 'such' / 'dir.md'), 'Speed', 'cmd'):
        print('b')
    out = capsys.readouterr()
    assert out.out == 'a\nb\n'
    assert out.err.count('\n') == 1 and 'cannot write' in out.err
