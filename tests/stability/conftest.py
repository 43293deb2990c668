"""Collects each stability case's one-line verdict and prints them all at the end of the run."""
import pytest

VERDICTS = []


@pytest.fixture
def record_verdict():
    def record(line: str):
        print(line)
        VERDICTS.append(line)
    return record


def pytest_terminal_summary(terminalreporter):
    if VERDICTS:
        terminalreporter.section("stability verdicts")
        for line in VERDICTS:
            terminalreporter.write_line(line)
