"""Shared test set-up: this folder is on ``sys.path``, so helper modules here (such as
:mod:`cli_driver`) import from every test folder."""
