#pragma once
/// \file diagnosis_text.h
/// Diagnoses (core/base/diagnosis.h) worded at the edge: each code's sentence through tr() in the
/// installed language, its numbers in the locale's digits (Persian digits in Persian), units and
/// symbols as they are, names (axes, trial ids) kept left to right. The command line prints
/// Diagnosis::english(); the wizard and the certificate show these.

#include "core/base/diagnosis.h"
#include "core/base/input_error.h"

#include <QString>

#include <vector>

namespace accelcal::ui {

/// The words of `d` in the installed language.
QString diagnosisText(const Diagnosis &d);
/// `parts`, each worded, joined by the language's "; ".
QString diagnosisList(const std::vector<Diagnosis> &parts);
/// The sentence of `code` with its %1 … %n (and %L, the list) unfilled: every code has one.
QString diagnosisTemplate(DiagnosisCode code);
/// `a` as the sentence shows it: a number in the locale's digits with the code's precision, the
/// name kept left to right, the word translated, the cited sentence worded.
QString diagnosisArgText(const DiagnosisArg &a);
/// An input error in the installed language: where (the file, its line) left to right, then
/// what is wrong, worded from its diagnosis; an error given as English text only, as it is.
QString inputErrorText(const InputError &e);
/// A word of diagnosisWords() (a model's name, as describe(ModelVariant) gives it) in the
/// installed language (context "DiagnosisWord"); any other text as it is, left to right.
QString diagnosisWord(const std::string &word);

} // namespace accelcal::ui
