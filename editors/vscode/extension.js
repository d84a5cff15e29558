// Starts `ecgc lsp` for the ECG file kinds (docs/editor.md). The server finds each file's
// project itself; the `ecg.prefs` setting names one project for all files instead.
const vscode = require('vscode');
const { LanguageClient } = require('vscode-languageclient/node');

let client;

function activate(context) {
  const config = vscode.workspace.getConfiguration('ecg');
  const command = config.get('server.path') || 'ecgc';
  const prefs = config.get('prefs') || '';
  const server = { command, args: ['lsp'] };
  client = new LanguageClient('ecg', 'ECG language server', { run: server, debug: server }, {
    documentSelector: ['ecg', 'ecg-ontology', 'ecg-tokens', 'ecg-morph', 'ecg-prefs'].map(
      (language) => ({ scheme: 'file', language })),
    initializationOptions: prefs ? { prefs } : {},
    synchronize: { configurationSection: 'ecg' },
  });
  client.start();
  context.subscriptions.push({ dispose: () => client && client.stop() });
}

function deactivate() {
  return client ? client.stop() : undefined;
}

module.exports = { activate, deactivate };
